#!/usr/bin/env bash
# Run time against error (issue 8): the lid-driven cavity (tutorials/cavity, periodic z) at
# several spacings and with the knobs that trade cost for accuracy, each run's wall time and
# particle-steps against its deviation from Ghia et al. (1982). Two phases, because the GPU
# machine carries no gcsphSample / gcsphCompareLines (tests/gpu/prepareDeviceCarry.sh):
#
#   runTimeVsError.sh run [options]       the solver runs (GPU machine or CPU): each run's
#                                         latest time folder, dictionaries, logs and record
#                                         in -out/runs/<name>/; with -pack (default where
#                                         $OUT is set) archived as accuracy-runs.tar.gz.part-*
#                                         (pieces of at most 15 MiB: the device tool returns
#                                         8 files of 16 MiB) and the folders removed
#   runTimeVsError.sh analyse SRC... [options]   on this machine: SRC folders holding runs/
#                                         or the archive's pieces; gcsphSample and
#                                         gcsphCompareLines on each run, then the table
#                                         (accuracy.dat, accuracy.md), the plot
#                                         (runTimeVsError.png, gnuplot), the cheapest
#                                         settings reaching 5, 2 and 1 %, and the observed
#                                         order of convergence in delta0 per setting
#
# run options:
#   -bin DIR         executables (default build/cpu/bin, build/cuda/bin, .device-carry/bin,
#                    PATH; on the GPU machine give .device-carry/bin)
#   -backend B       cpu | cuda (default cpu)
#   -delta0 "LIST"   spacings (default "0.05 0.025 0.0166666666666667 0.0125 0.01"; each must
#                    divide 1 m: 1/60, not 0.0167)
#   -settings LIST   comma-separated knob settings (default all of: base support2.4
#                    laplacianOff massOff gamma2 double courant0.2 courant0.3), or NAME:KEY=VALUE[+KEY=VALUE...]
#                    for another one (e.g. beta0.01:shifting/beta=0.01, or
#                    gam2cs20:massCorrection/Gamma=2+cs=20; a KEY is a path, / between levels)
#   -endTime T       physical end time [s] (default 15: steady from ~12 s at delta0 = 0.02,
#                    tutorials/cavity/README.md)
#   -writes N        writes per run (default 10: diagnostics rows for the steadiness check;
#                    only the latest time folder is kept)
#   -budget S        wall-clock budget per run [s] (default 540); a run stopped by it keeps
#                    the time it reached and is marked so; continue it with -resume
#   -parallel N      runs at the same time (default 1)
#   -resume DIR      continue the runs found in DIR/runs/<name> (an unpacked earlier output)
#                    from their latest time, without a new fill
#   -out DIR         (default $OUT, else build/accuracy)
#   -pack | -noPack  archive for the device tool's return or not
# analyse options:
#   -bin DIR         executables with gcsphSample and gcsphCompareLines (default build/cpu/bin, PATH)
#   -out DIR         table and plot (default tests/benchmarks/accuracy)
#
# Knob settings (each a change from the tutorial's support 3, laplacianCorrection yes,
# massCorrection Gamma 1, float, courantFactor 0.1): support2.4 (R = 2.4 delta0),
# laplacianOff (Bhat = I, sph/CorrectionSettings.hpp), massOff (Gamma 0), gamma2 (Gamma 2:
# the base stops at delta0 = 0.05 in the upstream lid corner, Gamma 2 holds it,
# tests/stability/RESULTS.md 2026-12-17), double,
# courant0.2, courant0.3. The error of a run is the larger of the maximum deviations of u
# on x = 0.5 and v on y = 0.5 from Ghia et al., over U_lid (gcsphCompareLines, wall ends
# excluded); the mean deviations are in the table too.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../stability/stabilityFunctions.sh"

declare -A knob=([base]="" [support2.4]="support=2.4" [laplacianOff]="laplacianCorrection=no"
                 [massOff]="massCorrection/Gamma=0" [gamma2]="massCorrection/Gamma=2" [double]="precision=double"
                 [courant0.2]="courantFactor=0.2" [courant0.3]="courantFactor=0.3")
allSettings="base support2.4 laplacianOff massOff gamma2 double courant0.2 courant0.3"

usage() { sed -n '2,53p' "$0"; exit "${1:-2}"; }

# ---------------------------------------------------------------------------- run phase
runPhase() {
    local binDir="" backend=cpu delta0s="0.05 0.025 0.0166666666666667 0.0125 0.01" settings=$allSettings
    local endTime=15 writes=10 budget=540 parallel=1 resume="" out=${OUT:-$stabRoot/build/accuracy}
    local pack=$([ -n "${OUT:-}" ] && echo yes || echo no)
    while [ $# -gt 0 ]; do
        case "$1" in
            -bin) binDir=$2; shift ;;
            -backend) backend=$2; shift ;;
            -delta0) delta0s=$2; shift ;;
            -settings) settings=${2//,/ }; shift ;;
            -endTime) endTime=$2; shift ;;
            -writes) writes=$2; shift ;;
            -budget) budget=$2; shift ;;
            -parallel) parallel=$2; shift ;;
            -resume) resume=$2; shift ;;
            -out) out=$2; shift ;;
            -pack) pack=yes ;;
            -noPack) pack=no ;;
            -help|--help|-h) usage 0 ;;
            *) echo "runTimeVsError run: unknown option $1" >&2; usage ;;
        esac
        shift
    done
    stabFindBin "$binDir" || exit 2
    local s
    for s in $settings; do
        if [ "${s#*:}" != "$s" ]; then knob[${s%%:*}]=${s#*:}; knob[${s%%:*}]=${knob[${s%%:*}]//+/ }
        elif [ -z "${knob[$s]+x}" ]; then echo "runTimeVsError: unknown setting '$s' ($allSettings, or NAME:KEY=VALUE+KEY=VALUE...)" >&2; exit 2
        fi
    done
    mkdir -p "$out/runs"
    echo "runTimeVsError run: settings ($settings) x delta0 ($delta0s), endTime $endTime s, budget $budget s, backend $backend, $stabBin"
    local d name kv
    for d in $delta0s; do
        for s in $settings; do
            s=${s%%:*}
            name=cavity-d$(awk -v d="$d" 'BEGIN { printf "%.3g", d }')-$s
            if [ "$parallel" -gt 1 ]; then
                while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do wait -n; done
                runOne "$name" "$d" "$s" &
            else
                runOne "$name" "$d" "$s"
            fi
        done
    done
    wait
    if [ "$pack" = yes ]; then
        (cd "$out" && tar czf - runs | split -b 15m -d - accuracy-runs.tar.gz.part- && rm -rf runs)
        local parts
        parts=$(ls "$out"/accuracy-runs.tar.gz.part-* | wc -l)
        echo "packed: $parts piece(s) $(du -ch "$out"/accuracy-runs.tar.gz.part-* | tail -n 1 | cut -f1)"
        [ "$parts" -gt 7 ] && echo "runTimeVsError: $parts pieces: more than the device tool returns (8 files); run fewer settings per call" >&2
    fi
}

runOne() { # name delta0 setting (uses run's locals through dynamic scope)
    local name=$1 d=$2 s=$3 dir=$out/runs/$1 kv key value t
    if [ -n "$resume" ] && [ -d "$resume/runs/$name/system" ]; then
        [ "$(cd "$resume" && pwd)/runs/$name" = "$(cd "$dir" 2>/dev/null && pwd)" ] || { rm -rf "$dir"; cp -r "$resume/runs/$name" "$dir"; }
        stabSet "$dir" endTime "$endTime" && stabSet "$dir" startFrom latestTime
    else
        {
            stabPrepare cavity "$dir" "$d" &&
            for kv in ${knob[$s]}; do key=${kv%%=*}; value=${kv#*=}; stabSet "$dir" "$key" "${value//_/ }" || exit 1; done &&
            stabFill cavity "$dir" && stabSetTarget "$dir" "-$endTime" "$writes"
        } > "$out/runs/$name.prepare.log" 2>&1 || { echo "$name: preparation failed (runs/$name.prepare.log)"; return; }
        mv "$out/runs/$name.prepare.log" "$dir/log.prepare"
    fi
    local previous
    previous=$(cat "$dir/steps.done" 2>/dev/null || echo 0)
    [ -f "$dir/log.gcsphSolve" ] && mv "$dir/log.gcsphSolve" "$dir/log.gcsphSolve.$(date +%s)"
    stabSolve "$dir" "$budget" "$backend"
    stabClassify "$dir" > "$dir/record"
    # Steps done over all sessions: from the solver's time (startFrom latestTime continues).
    local dt tNow
    dt=$(stabDeltaT "$dir"); tNow=$(stabLatestTime "$dir")
    awk -v t="$tNow" -v dt="$dt" 'BEGIN { printf "%d\n", t / dt + 0.5 }' > "$dir/steps.done"
    echo "setting=$s" >> "$dir/record"; echo "delta0=$d" >> "$dir/record"; echo "dt=$dt" >> "$dir/record"
    echo "endTime=$endTime" >> "$dir/record"; echo "stepsDone=$(cat "$dir/steps.done")" >> "$dir/record"
    # Wall time and particle-steps summed over the sessions of a resumed run.
    local wall0
    wall0=$(sed -n 's/^wallTotal=//p' "$dir/record.previous" 2>/dev/null); wall0=${wall0:-0}
    echo "wallTotal=$(awk -v a="$wall0" -v b="$(stabField "$dir/record" wall)" 'BEGIN { printf "%.2f", a + b }')" >> "$dir/record"
    cp "$dir/record" "$dir/record.previous"
    # Only the latest time folder travels back.
    for t in $(cd "$dir" && ls -d [0-9]* 2>/dev/null | grep -E '^[0-9.eE+-]+$'); do
        [ "$t" = "$tNow" ] || rm -rf "${dir:?}/$t"
    done
    echo "$(date +%T) $name: $(stabField "$dir/record" outcome), t = $tNow of $endTime s, $(stabField "$dir/record" wall) s, $(stabField "$dir/record" rate) particle-steps/s"
}

# ------------------------------------------------------------------------ analyse phase
analysePhase() {
    local binDir="" out=$here srcs=()
    while [ $# -gt 0 ]; do
        case "$1" in
            -bin) binDir=$2; shift ;;
            -out) out=$2; shift ;;
            -help|--help|-h) usage 0 ;;
            -*) echo "runTimeVsError analyse: unknown option $1" >&2; usage ;;
            *) srcs+=("$1") ;;
        esac
        shift
    done
    [ ${#srcs[@]} -gt 0 ] || { echo "runTimeVsError analyse: give the folder(s) of a run phase" >&2; usage; }
    local d
    for d in "$binDir" "${GCSPH_BIN:-}" "$stabRoot/build/cpu/bin" "$stabRoot/build/cuda/bin" "$(dirname "$(command -v gcsphSample 2>/dev/null || echo /x/x)")"; do
        [ -n "$d" ] && [ -x "$d/gcsphSample" ] && [ -x "$d/gcsphCompareLines" ] && { stabBin=$d; break; }
    done
    [ -n "${stabBin:-}" ] || { echo "runTimeVsError analyse: no gcsphSample / gcsphCompareLines (give -bin DIR)" >&2; exit 2; }
    accWork=$(mktemp -d); trap 'rm -rf "$accWork"' EXIT   # global: the trap runs after the function
    local work=$accWork
    mkdir -p "$work/runs" "$out"
    local src
    for src in "${srcs[@]}"; do
        if ls "$src"/accuracy-runs.tar.gz.part-* > /dev/null 2>&1; then
            cat "$src"/accuracy-runs.tar.gz.part-* | tar xzf - -C "$work" || { echo "cannot unpack $src" >&2; exit 1; }
        elif [ -d "$src/runs" ]; then
            cp -r "$src/runs/." "$work/runs/"
        else
            echo "runTimeVsError analyse: $src holds neither runs/ nor accuracy-runs.tar.gz.part-*" >&2; exit 1
        fi
    done
    local dat=$out/accuracy.dat dir name rec lines
    {
        echo "# run time against error (tests/benchmarks/accuracy/runTimeVsError.sh), analysed $(date -u +%F)"
        echo "# deviations from Ghia et al. (1982) over U_lid (gcsphCompareLines, wall ends excluded) at the run's latest time"
        echo "# name setting delta0 particles steps t endTime reached outcome wall particleSteps rate maxU maxV meanU meanV error keChange meanRho"
    } > "$dat"
    for dir in "$work"/runs/*/; do
        dir=${dir%/}; name=$(basename "$dir"); rec=$dir/record
        [ -f "$rec" ] || continue
        local t setting d0 particles steps wall rate reached keChange meanRho
        t=$(stabLatestTime "$dir")
        setting=$(stabField "$rec" setting); d0=$(stabField "$rec" delta0); particles=$(stabField "$rec" particles)
        steps=$(stabField "$rec" stepsDone); wall=$(stabField "$rec" wallTotal); rate=$(stabField "$rec" rate)
        reached=$(awk -v t="$t" -v e="$(stabField "$rec" endTime)" 'BEGIN { print (t + 0 >= e * (1 - 1e-6)) ? "yes" : "no" }')
        # The kinetic energy's relative change over the last fifth of the run (steadiness).
        # (A resumed run has one diagnostics.dat per start time: their rows in time order.)
        keChange=$(cat "$dir"/postProcessing/diagnostics/*/diagnostics.dat 2>/dev/null | grep -v '^#' | sort -g |
            awk '{ n++; t[n] = $1; k[n] = $2 } END {
                if (n < 2) { print "-"; exit }
                for (i = n; i > 1 && t[i] > 0.8 * t[n]; --i);
                printf "%.3g\n", (k[n] - k[i]) / k[n] }')
        # The last write's mean rho/rho0 (diagnostics.dat's 10th column: the closed cavity's
        # density drift, tests/stability/RESULTS.md).
        meanRho=$(cat "$dir"/postProcessing/diagnostics/*/diagnostics.dat 2>/dev/null | grep -v '^#' | sort -g |
            awk 'NF >= 10 { m = $10 } END { print (m == "" ? "-" : m) }')
        lines=""
        if [ "$t" != none ] && [ "$t" != 0 ] &&
           "$stabBin/gcsphSample" -case "$dir" -noBanner -time "$t" > "$dir/log.gcsphSample" 2>&1 &&
           "$stabBin/gcsphCompareLines" -case "$dir" -noBanner -time "$t" > "$dir/log.gcsphCompareLines" 2>&1; then
            lines=$(awk '/^line / { dev[$2 "_max"] = $6; dev[$2 "_mean"] = $8 } END {
                printf "%s %s %s %s", dev["uVertical_max"], dev["vHorizontal_max"], dev["uVertical_mean"], dev["vHorizontal_mean"] }' \
                "$dir/log.gcsphCompareLines")
        fi
        read -r mu mv au av <<< "${lines:-- - - -}"
        local err
        err=$(awk -v a="$mu" -v b="$mv" 'BEGIN { if (a == "-" || b == "-" || a == "" || b == "") print "-"; else printf "%.4g", (a + 0 > b + 0 ? a : b) }')
        echo "$name ${setting:--} ${d0:--} ${particles:--} ${steps:--} $t $(stabField "$rec" endTime) $reached $(stabField "$rec" outcome)" \
             "${wall:--} $(awk -v p="$particles" -v s="$steps" 'BEGIN { if (p == "" || p == "-") print "-"; else printf "%.4g", p * s }')" \
             "${rate:--} ${mu:--} ${mv:--} ${au:--} ${av:--} $err ${keChange:--} ${meanRho:--}" >> "$dat"
    done
    summarise "$dat" "$out"
    plotRunTimeVsError "$dat" "$out/runTimeVsError.png"
    echo "table: $dat, $out/accuracy.md"
}

# accuracy.md: the table, the cheapest runs per level, the order of convergence per setting.
summarise() { # dat out
    local dat=$1 md=$2/accuracy.md
    {
        echo "| run | setting | delta0 | particles | steps | t [s] | at endTime | wall [s] | particle-steps | particle-steps/s | max dev u | max dev v | mean dev u | mean dev v | KE change, last fifth | mean rho/rho0 |"
        echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
        awk 'function pct(x) { return x == "-" ? "-" : sprintf("%.2f %%", 100 * x) }
             !/^#/ { printf "| %s | %s | %.4g | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                     $1, $2, $3, $4, $5, $6, $8, $10, $11, $12, pct($13), pct($14), pct($15), pct($16), $18, (NF >= 19 ? $19 : "-") }' "$dat"
        echo
        echo "Cheapest run reaching each level (error = the larger max deviation of u and v over U_lid; wall time on the run's"
        echo "device; runs that reached endTime only; the table's last column says how steady each was):"
        echo
        for level in 0.05 0.02 0.01; do
            awk -v L="$level" '!/^#/ && $8 == "yes" && $17 != "-" && $17 + 0 <= L && $10 != "-" {
                    if (best == "" || $10 + 0 < w) { best = $1; w = $10 + 0; e = $17; s = $2; d = $3 } }
                 END { if (best == "") printf "- %g %%: no run reaches it\n", 100 * L
                       else printf "- %g %%: %s (setting %s, delta0 %.4g): %.4g s, error %.2f %%\n", 100 * L, best, s, d, w, 100 * e }' "$dat"
        done
        echo
        echo "Observed order of convergence in delta0 (least-squares slope of log error against log delta0, per setting; runs"
        echo "that reached endTime; meaningful only where the flow is steady at endTime):"
        echo
        awk '!/^#/ && $8 == "yes" && $17 != "-" && $17 > 0 { n[$2]++; x = log($3); y = log($17); sx[$2] += x; sy[$2] += y; sxx[$2] += x * x; sxy[$2] += x * y
                                                  pts[$2] = pts[$2] sprintf(" %.4g:%.3g%%", $3, 100 * $17) }
             END { for (s in n) { if (n[s] < 2) { printf "- %s: one spacing only (%s)\n", s, pts[s]; continue }
                                  den = n[s] * sxx[s] - sx[s] * sx[s]
                                  printf "- %s: order %.2f over %d spacings (delta0:error%s)\n", s, (n[s] * sxy[s] - sx[s] * sy[s]) / den, n[s], pts[s] } }' "$dat" | sort
    } > "$md"
    sed -n '/^Cheapest/,$p' "$md"
}

# The log-log plot: error against wall time, one curve per setting (over delta0), the
# Pareto front (no other run both cheaper and more accurate) as a step line.
plotRunTimeVsError() { # dat png
    if ! command -v gnuplot > /dev/null 2>&1; then
        echo "runTimeVsError: gnuplot is not installed; $2 not made (apt-get install gnuplot-nox)"; return 0
    fi
    local tmp s i=0 plots=""
    tmp=$(mktemp -d)
    awk '!/^#/ && $17 != "-" && $10 != "-" && $10 > 0 { print $10, $17 }' "$1" | sort -g |
        awk '{ if (NR == 1 || $2 < best) { best = $2; print } }' > "$tmp/pareto"
    for s in $(awk '!/^#/ && $17 != "-" { print $2 }' "$1" | awk '!seen[$0]++'); do
        awk -v s="$s" '!/^#/ && $2 == s && $17 != "-" && $10 > 0 { print $3, $10, $17 }' "$1" | sort -g -r > "$tmp/s$i"
        plots="$plots \"$tmp/s$i\" using 2:(100*\$3) with linespoints lw 2 pt 7 title \"$s\","
        i=$((i + 1))
    done
    [ $i -gt 0 ] || { echo "runTimeVsError: no run with an error to plot"; rm -rf "$tmp"; return 0; }
    gnuplot <<GNUPLOT
set terminal pngcairo size 1000,700 font ",11"
set output "$2"
set logscale xy
set grid
set xlabel "wall time [s]"
set ylabel "max deviation from Ghia et al. / U_{lid} [%]"
set title "Lid-driven cavity, Re = 100: error against run time (points along a curve: delta0 from coarse to fine)"
set key outside right
plot $plots "$tmp/pareto" using 1:(100*\$2) with steps lw 3 lc rgb "black" dt 2 title "Pareto front", \
     "$tmp/pareto" using 1:(100*\$2) with points pt 6 ps 2.5 lc rgb "black" notitle
GNUPLOT
    local rc=$?
    rm -rf "$tmp"
    [ $rc -eq 0 ] && echo "runTimeVsError: $2"
}

case "${1:-}" in
    run) shift; runPhase "$@" ;;
    analyse|analyze) shift; analysePhase "$@" ;;
    *) usage ;;
esac
