#!/usr/bin/env bash
# The stability sweep of issue 8: runs a case over planes of scheme parameters, each other
# parameter at its base value, and maps where the scheme is stable. Per run: stable /
# unstable (and whether it stopped cleanly: the message of NUMERICS.md "Diagnostics", the
# last good time folder intact and readable), the step and time where it failed and where,
# the growth of max|rho/rho0 - 1| and of the kinetic energy over the writes, wall time and
# particle-steps/s. Output in -out: map.dat (one row per run), map.md (the same as a table),
# planes.md (each plane as a table of its two parameters' values, ./planeTables),
# runs.tar.gz (each run's logs, diagnostics.dat and record) and, where gnuplot is installed,
# stabilityMap.png (./plotStabilityMap). README.md beside this script says how to run it on
# the GPU machine.
#
# Usage: tests/stability/stabilitySweep.sh [options]
#   -bin DIR          the gcsph executables (default: build/cpu/bin, build/cuda/bin,
#                     .device-carry/bin, PATH; on the GPU machine give .device-carry/bin)
#   -backend B        cpu | cuda (default cpu)
#   -cases LIST       comma-separated case names (default cavity; -listCases prints them)
#   -delta0 D         lattice spacing (default: the case's, cavity 0.02; -quick: 0.1)
#   -steps N          steps of (24) per run (default 100000; -quick 200)
#   -endTime T        a physical end time [s] instead of -steps
#   -writes N         writes per run, the rows the growth is measured on (default 20; -quick 4)
#   -budget S         wall-clock budget per run [s] (default 3600; -quick 120): then the run is
#                     stopped (SIGTERM: it writes its time and exits) and recorded as "budget"
#   -parallel N       runs at the same time (default 1)
#   -planes LIST      the planes, comma-separated P1:P2 (or one P for a line); default
#                     courantFactor:cs,courantFactor:Gamma,beta:Gamma,beta:disorder,support:disorder
#   -values P=V1/V2   the values of a parameter (repeatable), e.g. -values courantFactor=0.1/0.3
#   -set KEY=VALUE    a further setting of every run (repeatable; '_' for a blank, as
#                     tests/gpu/cavityRuns.sh), e.g. -set precision=double; applied after
#                     the swept parameters (map.dat's columns show what the sweep set)
#   -only REGEX       only the runs whose name matches (grep -E)
#   -out DIR          results (default $OUT, else build/stability)
#   -work DIR         case folders (default a temporary folder, removed at the end)
#   -keep             keep each case folder in -work with its latest time folder
#   -quick            the case's quickDelta0, 200 steps, 4 writes, three or two values a
#                     parameter: a check of the sweep itself in minutes on the CPU
#   -list             print the runs and exit
# Parameters: courantFactor (s of (24)); cs (multiples of the case's U_max); beta
# (shifting (17)); Gamma (mass correction (14)); support (R / delta0); disorder (initial
# lattice disorder / delta0, system/particleDict). Base: the tutorial's 0.1, 10, 0.1, 1, 3, 0.
# Exit status 1 when a run did not end cleanly (crash, hang, error, or an instability
# without an intact last time folder): the issue's "never a crash, never a hang".
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/stabilityFunctions.sh"

params=(courantFactor cs beta Gamma support disorder)
declare -A base=([courantFactor]=0.1 [cs]=10 [beta]=0.1 [Gamma]=1 [support]=3 [disorder]=0)
declare -A values=([courantFactor]="0.1 0.2 0.3 0.4 0.5 0.6" [cs]="5 10 20" [beta]="0 0.001 0.01 0.1"
                   [Gamma]="0 1 2" [support]="2.4 3" [disorder]="0 0.1 0.2 0.3")
declare -A quickValues=([courantFactor]="0.1 0.3 0.6" [cs]="5 10 20" [beta]="0 0.1" [Gamma]="0 1"
                        [support]="2.4 3" [disorder]="0 0.3")
planes="courantFactor:cs,courantFactor:Gamma,beta:Gamma,beta:disorder,support:disorder"
binDir="" backend=cpu cases=cavity delta0="" steps="" endTime="" writes="" budget="" parallel=1
only="" out=${OUT:-$stabRoot/build/stability} work="" keep=no quick=no list=no
extras=(); declare -A valuesGiven=()
usage() { sed -n '12,41p' "$0"; exit "${1:-2}"; }
while [ $# -gt 0 ]; do
    case "$1" in
        -bin) binDir=$2; shift ;;
        -backend) backend=$2; shift ;;
        -cases) cases=$2; shift ;;
        -delta0) delta0=$2; shift ;;
        -steps) steps=$2; shift ;;
        -endTime) endTime=$2; shift ;;
        -writes) writes=$2; shift ;;
        -budget) budget=$2; shift ;;
        -parallel) parallel=$2; shift ;;
        -planes) planes=$2; shift ;;
        -values) valuesGiven[${2%%=*}]=${2#*=}; shift ;;
        -set) extras+=("$2"); shift ;;
        -only) only=$2; shift ;;
        -out) out=$2; shift ;;
        -work) work=$2; shift ;;
        -keep) keep=yes ;;
        -quick) quick=yes ;;
        -list) list=yes ;;
        -listCases) stabCaseNames; exit 0 ;;
        -help|--help|-h) usage 0 ;;
        *) echo "stabilitySweep: unknown option $1" >&2; usage ;;
    esac
    shift
done
if [ $quick = yes ]; then
    for p in "${params[@]}"; do values[$p]=${quickValues[$p]}; done
    steps=${steps:-200}; writes=${writes:-4}; budget=${budget:-120}
fi
steps=${steps:-100000}; writes=${writes:-20}; budget=${budget:-3600}
for p in "${!valuesGiven[@]}"; do
    [ -n "${base[$p]:-}" ] || { echo "stabilitySweep: -values: unknown parameter '$p' (${params[*]})" >&2; exit 2; }
    values[$p]=${valuesGiven[$p]//\// }
done
target=$steps; [ -n "$endTime" ] && target=-$endTime

# The runs: every point of every plane, each once (the base and the lines are shared).
declare -A seen=()
runs=()   # name|case|v1 v2 v3 v4 v5 v6|planes
declare -A runPlanes=()
for c in ${cases//,/ }; do
    declare -F "stabCase_${c}_prepare" > /dev/null || { echo "stabilitySweep: unknown case '$c' ($(stabCaseNames | xargs))" >&2; exit 2; }
    for plane in ${planes//,/ }; do
        IFS=: read -r p q <<< "$plane"
        for x in $p ${q:-}; do
            [ -n "${base[$x]:-}" ] || { echo "stabilitySweep: -planes: unknown parameter '$x' (${params[*]})" >&2; exit 2; }
        done
        qValues=none; [ -n "${q:-}" ] && qValues=${values[$q]}
        for vp in ${values[$p]}; do
            for vq in $qValues; do
                declare -A v=(); for x in "${params[@]}"; do v[$x]=${base[$x]}; done
                v[$p]=$vp; [ -n "${q:-}" ] && v[$q]=$vq
                name=$c
                for x in "${params[@]}"; do
                    awk -v a="${v[$x]}" -v b="${base[$x]}" 'BEGIN { exit !(a + 0 == b + 0) }' || name="$name-$x${v[$x]}"
                done
                [ "$name" = "$c" ] && name="$c-base"
                runPlanes[$name]="${runPlanes[$name]:+${runPlanes[$name]},}$plane"
                [ -n "${seen[$name]:-}" ] && continue
                seen[$name]=1
                [ -n "$only" ] && ! grep -qE -- "$only" <<< "$name" && continue
                vals=""; for x in "${params[@]}"; do vals="$vals ${v[$x]}"; done
                runs+=("$name|$c|${vals# }")
                unset v
            done
        done
    done
done
if [ $list = yes ]; then
    for r in "${runs[@]}"; do IFS='|' read -r name c vals <<< "$r"; echo "$name  ($vals)  planes ${runPlanes[$name]}"; done
    echo "${#runs[@]} runs"
    exit 0
fi
[ ${#runs[@]} -gt 0 ] || { echo "stabilitySweep: no run selected" >&2; exit 2; }
stabFindBin "$binDir" || exit 2
mkdir -p "$out/runs"
if [ -z "$work" ]; then work=$(mktemp -d); removeWork=yes; else mkdir -p "$work"; removeWork=no; fi

# The case of one run, prepared, filled and solved; a failure before the solver returns 1
# with the reason on the first line of the output.
prepareAndSolve() { # case dir delta0 "values"
    local c=$1 dir=$2 d0=$3 umax i x kv key value
    local -a vals=($4)
    umax=$(stabCase_"$c"_umax)
    stabPrepare "$c" "$dir" "$d0" || { echo "prepare failed"; return 1; }
    for i in "${!params[@]}"; do
        x=${params[$i]}; value=${vals[$i]}
        case $x in
            courantFactor) stabSet "$dir" courantFactor "$value" ;;
            cs) stabSet "$dir" cs "$(awk -v m="$value" -v u="$umax" 'BEGIN { printf "%.12g", m * u }')" ;;
            beta) stabSet "$dir" shifting/beta "$value" ;;
            Gamma) stabSet "$dir" massCorrection/Gamma "$value" ;;
            support) stabSet "$dir" support "$value" ;;
            disorder) stabSet "$dir" disorder "$value" ;;
        esac || { echo "setting $x failed"; return 1; }
    done
    for kv in "${extras[@]}"; do
        key=${kv%%=*}; value=${kv#*=}; value=${value//_/ }
        stabSet "$dir" "$key" "$value" || { echo "-set $kv failed"; return 1; }
    done
    stabFill "$c" "$dir" || { echo "pre-processing failed:"; tail -n 5 "$dir"/log.gcsph*; return 1; }
    stabSetTarget "$dir" "$target" "$writes" || { echo "setting the target failed"; return 1; }
    stabSolve "$dir" "$budget" "$backend"
}

runOne() { # name case "values"
    local name=$1 c=$2 dir=$work/$1 rec=$out/runs/$1 d0
    mkdir -p "$rec"
    d0=${delta0:-$([ $quick = yes ] && stabCase_"$c"_quickDelta0 || stabCase_"$c"_delta0)}
    if ! prepareAndSolve "$c" "$dir" "$d0" "$3" > "$rec/prepare.log" 2>&1; then
        printf 'outcome=error\nclean=no\nreason=%s\n' "$(head -n 1 "$rec/prepare.log" | tr ' ' '_')" > "$rec/record"
    else
        stabClassify "$dir" > "$rec/record"
    fi
    echo "delta0=$d0" >> "$rec/record"
    for f in log.gcsphFillFluid log.gcsphMeshSolids log.gcsphSolve log.readBack postProcessing/diagnostics/0/diagnostics.dat \
             system/controlDict system/sphSchemes constant/transportProperties system/particleDict; do
        [ -f "$dir/$f" ] && cp "$dir/$f" "$rec/"
    done
    if [ $keep = yes ]; then
        local last
        last=$(stabLatestTime "$dir")
        for t in $(cd "$dir" && ls -d [0-9]* 2>/dev/null); do [ "$t" = "$last" ] || rm -rf "${dir:?}/$t"; done
    else
        rm -rf "$dir"
    fi
    echo "$(date +%T) $name: $(stabField "$rec/record" outcome) (clean $(stabField "$rec/record" clean)), step $(stabField "$rec/record" stepEnd)/$(stabField "$rec/record" steps), t $(stabField "$rec/record" tEnd), $(stabField "$rec/record" wall) s"
}

echo "stabilitySweep: ${#runs[@]} runs, backend $backend, target $([ -n "$endTime" ] && echo "t = $endTime s" || echo "$steps steps"), $writes writes, budget $budget s, $parallel at a time, executables $stabBin"
for r in "${runs[@]}"; do
    IFS='|' read -r name c vals <<< "$r"
    if [ "$parallel" -gt 1 ]; then
        while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n; done
        runOne "$name" "$c" "$vals" &
    else
        runOne "$name" "$c" "$vals"
    fi
done
wait

# map.dat and map.md.
{
    echo "# stability map (tests/stability/stabilitySweep.sh), $(date -u +%F), backend $backend, $writes writes, budget $budget s"
    echo "# base $(for x in "${params[@]}"; do printf '%s %s ' "$x" "${base[$x]}"; done)"
    for x in "${params[@]}"; do echo "# values $x ${values[$x]}"; done
    echo "# planes ${planes//,/ }"
    echo "# name case delta0 courantFactor csFactor beta Gamma support disorder outcome clean steps stepEnd tEnd reason where densErr0 densErrEnd densRate ke0 keEnd keRate guard wall rate particles readBack planes"
    for r in "${runs[@]}"; do
        IFS='|' read -r name c vals <<< "$r"
        rec=$out/runs/$name/record
        row="$name $c $(stabField "$rec" delta0) $vals"
        for k in outcome clean steps stepEnd tEnd reason where densErr0 densErrEnd densRate ke0 keEnd keRate guard wall rate particles readBack; do
            v=$(stabField "$rec" $k); row="$row ${v:--}"
        done
        echo "$row ${runPlanes[$name]}"
    done
} > "$out/map.dat"
awk 'BEGIN { print "| run | outcome | clean | step reached / target | t [s] | where (reason) | max\\|rho/rho0-1\\| first -> last (rate 1/s) | KE [J] first -> last (rate 1/s) | guard | wall [s] | particle-steps/s |"
             print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |" }
     !/^#/ { printf "| %s | %s | %s | %s / %s | %s | %s (%s) | %s -> %s (%s) | %s -> %s (%s) | %s | %s | %s |\n",
             $1, $10, $11, $13, $12, $14, $16, $15, $17, $18, $19, $20, $21, $22, $23, $24, $25 }' "$out/map.dat" > "$out/map.md"
python3 "$here/planeTables" "$out/map.dat" > "$out/planes.md" || echo "stabilitySweep: planes.md not made" >&2
(cd "$out" && tar czf runs.tar.gz runs && rm -rf runs)
[ "${removeWork:-no}" = yes ] && rm -rf "$work"
"$here/plotStabilityMap" "$out/map.dat" "$out/stabilityMap.png"

echo "== outcomes"
awk '!/^#/ { n[$10]++ } END { for (o in n) printf "  %-9s %d\n", o, n[o] }' "$out/map.dat"
unclean=$(awk '!/^#/ && $11 != "yes" && $10 != "budget" { print $1 " (" $10 ", " $15 ")" }' "$out/map.dat")
budgetUnclean=$(awk '!/^#/ && $11 != "yes" && $10 == "budget" { print $1 }' "$out/map.dat")
echo "map: $out/map.dat, $out/map.md, $out/planes.md"
[ -n "$budgetUnclean" ] && echo "budget runs whose last time folder did not read back: $budgetUnclean"
if [ -n "$unclean" ] || [ -n "$budgetUnclean" ]; then
    echo "runs that did not end cleanly:"; echo "$unclean" | sed 's/^/  /'
    exit 1
fi
echo "every run ended cleanly (stable, budget, or the instability stop with an intact last time folder)"
