# Shell functions of the stability runs (issue 8), sourced by stabilitySweep.sh,
# quickStability.sh, adversarialScenes.sh and tests/benchmarks/accuracy/runTimeVsError.sh.
# They run on the development machine and on the GPU machine (with .device-carry/bin:
# gcsphSolve, gcsphFillFluid, gcsphDictionary, gcsphCheckParticles, gcsphMeshSolids).
#
#   stabFindBin [DIR]            sets stabBin: DIR, $GCSPH_BIN, build/cpu/bin, build/cuda/bin,
#                                .device-carry/bin or the PATH's gcsphSolve, the first that has it
#   stabCaseNames                the cases one can name (below: stabCase_<name>_* functions)
#   stabPrepare CASE DIR DELTA0  a fresh copy of the case's tutorial at DELTA0 in DIR
#   stabFill CASE DIR            its pre-processing (gcsphMeshSolids with bodies, gcsphFillFluid)
#   stabSet DIR KEY VALUE        sets KEY in the dictionary of DIR that holds it
#   stabDeltaT DIR               the time step (24) the solver will use
#   stabSetTarget DIR STEPS|-ENDTIME WRITES   endTime (STEPS steps of (24), or -ENDTIME s) and
#                                WRITES evenly spaced writes
#   stabSolve DIR BUDGET BACKEND runs gcsphSolve under `timeout` (TERM at BUDGET s, KILL 60 s
#                                later), log in DIR/log.gcsphSolve, rc and wall time in DIR/run.rc
#   stabClassify DIR             the run's record (key=value lines, below) to stdout
#
# A record (stabClassify): outcome stable | unstable | budget | hang (no exit 60 s after the
# budget's SIGTERM, or killed otherwise: exit 137) | crash (another signal) | error;
# clean (yes: a stable run, or an unstable one that stopped with the message of NUMERICS.md
# "Diagnostics", no temporary folder left and a last time folder that reads back); steps (the
# target), stepEnd (the failing step, or the last step done), tEnd, reason and where (of the
# instability), densErr0/densErrEnd/densRate (max|rho/rho0 - 1| at the first and the last
# write, and the rate [1/s] of a least-squares fit of its log over the second half of the
# writes), ke0/keEnd/keRate (the same for the kinetic energy), guard (interventions at the
# last write), wall [s] of gcsphSolve, rate (particle-steps/s of the solver's last progress
# line), particles, lastGood (the latest time folder), readBack (ok | failed | none).

# Cases: stabCase_<name>_source (the tutorial), _umax (the design speed U_max [m/s] that cs
# multiples and the lid-speed scene refer to), _delta0 and _quickDelta0 (defaults),
# _prepare DIR DELTA0 (geometry at that spacing) and _fill DIR. Add a case by defining these.

stabRoot=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

stabFindBin() {
    local d
    for d in "${1:-}" "${GCSPH_BIN:-}" "$stabRoot/build/cpu/bin" "$stabRoot/build/cuda/bin" "$stabRoot/.device-carry/bin" \
             "$(dirname "$(command -v gcsphSolve 2>/dev/null || echo /nonexistent/x)")"; do
        if [ -n "$d" ] && [ -x "$d/gcsphSolve" ]; then
            stabBin=$(cd "$d" && pwd)
            # The carried binaries bring their OpenMP runtime.
            [ -d "$stabBin/../lib" ] && export LD_LIBRARY_PATH=$stabBin/../lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
            return 0
        fi
    done
    echo "stability: no gcsphSolve found (give -bin DIR, or set GCSPH_BIN)" >&2
    return 1
}

stabDict() { "$stabBin/gcsphDictionary" "$@"; }

# Keys that no tutorial file holds yet, and the file they go to.
stabNewKeyFile() {
    case "$1" in
        disorder|disorderSeed) echo system/particleDict ;;
        maxDensityVariation|timePrecision) echo system/controlDict ;;
        expectedMaxSpeed|courantFactor|laplacianCorrection|wallViscousTerm) echo system/sphSchemes ;;
        bodies/*) echo constant/solidsDict ;;
        *) return 1 ;;
    esac
}

stabSet() { # dir key value
    local f
    for f in system/controlDict system/sphSchemes constant/boundaryConditions constant/transportProperties \
             system/particleDict constant/solidsDict system/sampleDict; do
        [ -f "$1/$f" ] || continue
        if stabDict "$1/$f" -entry "$2" > /dev/null 2>&1; then
            stabDict "$1/$f" -entry "$2" -set "$3" > /dev/null || return 1
            return 0
        fi
    done
    f=$(stabNewKeyFile "$2") || { echo "stability: $2 is in none of the case's dictionaries" >&2; return 1; }
    stabDict "$1/$f" -entry "$2" -set "$3" > /dev/null
}

stabGet() { stabDict "$1/$2" -entry "$3" 2>/dev/null; }

stabCaseNames() { declare -F | sed -n 's/^declare -f stabCase_\(.*\)_prepare$/\1/p'; }

stabPrepare() { # case dir delta0
    declare -F "stabCase_$1_prepare" > /dev/null || { echo "stability: unknown case '$1' (cases: $(stabCaseNames | xargs))" >&2; return 1; }
    local src
    src=$(stabCase_"$1"_source)
    rm -rf "$2" && cp -r "$stabRoot/$src" "$2" || return 1
    # A copy of a tutorial that was run holds its outputs: start clean.
    (cd "$2" && rm -rf log.* postProcessing VTK [0-9]* ./*.png)
    stabCase_"$1"_prepare "$2" "$3"
}

stabFill() { # case dir
    stabCase_"$1"_fill "$2"
}

# The lid-driven cavity (tutorials/cavity): periodic z over at least 0.1 and 2 x 3 delta0
# (a periodic length must be at least twice the largest support, 3 delta0), U_lid = 1.
stabCase_cavity_source() { echo tutorials/cavity; }
stabCase_cavity_umax() { echo 1; }
stabCase_cavity_delta0() { echo 0.02; }
stabCase_cavity_quickDelta0() { echo 0.1; }
stabCase_cavity_prepare() { # dir delta0
    local B
    B=$(awk -v d="$2" 'BEGIN { n = int(0.1 / d + 0.5); if (n < 6) n = 6; printf "%.12g", n * d }')
    stabSet "$1" delta0 "$2" && stabSet "$1" domain/max "(1 1 $B)" && stabSet "$1" fluidRegions/cavity/max "(1 1 $B)" || return 1
    stabSetSampleDepth "$1" "$B"
}
stabCase_cavity_fill() { "$stabBin/gcsphFillFluid" -case "$1" -noBanner > "$1/log.gcsphFillFluid" 2>&1; }

# The same cavity with the paper's symmetry planes on z (B = 0.1, at least one lattice
# cell): the variant that fails in the top-left corner (RESULTS.md, tutorials/cavity/README.md).
stabCase_cavitySymmetry_source() { echo tutorials/cavity; }
stabCase_cavitySymmetry_umax() { echo 1; }
stabCase_cavitySymmetry_delta0() { echo 0.02; }
stabCase_cavitySymmetry_quickDelta0() { echo 0.1; }
stabCase_cavitySymmetry_prepare() {
    local B
    B=$(awk -v d="$2" 'BEGIN { n = int(0.1 / d + 0.5); if (n < 1) n = 1; printf "%.12g", n * d }')
    stabSet "$1" delta0 "$2" && stabSet "$1" domain/max "(1 1 $B)" && stabSet "$1" fluidRegions/cavity/max "(1 1 $B)" &&
        stabSet "$1" zMin/type symmetry && stabSet "$1" zMax/type symmetry || return 1
    stabSetSampleDepth "$1" "$B"
}
stabCase_cavitySymmetry_fill() { stabCase_cavity_fill "$1"; }

# The cavity's centre lines at the z mid-plane of a depth B (gcsphSample, runTimeVsError.sh).
stabSetSampleDepth() { # dir B
    local z
    z=$(awk -v b="$2" 'BEGIN { printf "%.12g", b / 2 }')
    stabSet "$1" lines/uVertical/start "(0.5 0 $z)" && stabSet "$1" lines/uVertical/end "(0.5 1 $z)" &&
        stabSet "$1" lines/vHorizontal/start "(0 0.5 $z)" && stabSet "$1" lines/vHorizontal/end "(1 0.5 $z)"
}

# The settling cylinder (tutorials/settlingCylinder) in the quick box of its Allrun -quick
# (10 x 15 mm, released at (5, 10) mm), B = 10 delta0, deltaT from (24) so that the
# courant factor acts. U_max = expectedMaxSpeed 0.07 m/s. Not in the default case list
# (a double-precision coupled run: on the CPU 1e5 steps take hours); name it to run it.
stabCase_settlingCylinder_source() { echo tutorials/settlingCylinder; }
stabCase_settlingCylinder_umax() { echo 0.07; }
stabCase_settlingCylinder_delta0() { echo 5e-4; }
stabCase_settlingCylinder_quickDelta0() { echo 5e-4; }
stabCase_settlingCylinder_prepare() {
    (cd "$1" && PATH="$stabBin:$PATH" GCSPH_ROOT="$stabRoot" ./setResolution "$2" 10e-3 15e-3 5e-3 10e-3 > /dev/null) &&
        stabSet "$1" deltaT auto
}
stabCase_settlingCylinder_fill() {
    "$stabBin/gcsphMeshSolids" -case "$1" -noBanner > "$1/log.gcsphMeshSolids" 2>&1 &&
        "$stabBin/gcsphFillFluid" -case "$1" -noBanner > "$1/log.gcsphFillFluid" 2>&1
}

# (24): dt = s min(delta0 / (cs + U_max), delta0^2 / nu), as libraries/sph/TimeStepControl.hpp;
# a fixed deltaT as it stands.
stabDeltaT() { # dir
    local dt s umax cs nu d0
    dt=$(stabGet "$1" system/controlDict deltaT)
    if [ -n "$dt" ] && [ "$dt" != auto ]; then echo "$dt"; return; fi
    s=$(stabGet "$1" system/sphSchemes courantFactor); umax=$(stabGet "$1" system/sphSchemes expectedMaxSpeed)
    cs=$(stabGet "$1" constant/transportProperties cs); nu=$(stabGet "$1" constant/transportProperties nu)
    d0=$(stabGet "$1" system/particleDict delta0)
    awk -v s="${s:-0.1}" -v u="${umax:-0}" -v c="$cs" -v nu="$nu" -v d="$d0" 'BEGIN {
        l = d / (c + u); if (nu > 0 && d * d / nu < l) l = d * d / nu; printf "%.17g\n", s * l }'
}

stabSetTarget() { # dir steps|-endTime writes
    local end dt
    if [ "${2#-}" != "$2" ]; then
        end=${2#-}
    else
        dt=$(stabDeltaT "$1")
        end=$(awk -v n="$2" -v dt="$dt" 'BEGIN { printf "%.17g", n * dt }')
    fi
    stabSet "$1" endTime "$end" && stabSet "$1" writeControl runTime &&
        stabSet "$1" writeInterval "$(awk -v e="$end" -v w="$3" 'BEGIN { printf "%.17g", e / w }')" &&
        stabSet "$1" writeVTK no && stabSet "$1" writeFormat binary && stabSet "$1" startFrom startTime &&
        stabSet "$1" timePrecision 10
}

stabSolve() { # dir budget backend
    local start rc
    start=$(date +%s.%N)
    timeout -k 60 "$2" "$stabBin/gcsphSolve" -case "$1" -noBanner -backend "$3" > "$1/log.gcsphSolve" 2>&1
    rc=$?
    echo "rc=$rc wall=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')" > "$1/run.rc"
    return 0
}

# The latest time folder of a case ("none" if there is none but 0).
stabLatestTime() {
    local t
    t=$(cd "$1" && ls -d [0-9]* 2>/dev/null | grep -E '^[0-9.eE+-]+$' | sort -g | tail -n 1)
    echo "${t:-none}"
}

stabClassify() { # dir
    local dir=$1 log=$1/log.gcsphSolve rc wall outcome clean steps stepEnd tEnd reason where rate particles
    local last readBack=none msg
    read -r rc wall <<< "$(sed 's/rc=\([0-9]*\) wall=\(.*\)/\1 \2/' "$dir/run.rc")"
    steps=$(sed -n 's/^.*Time step [^ ]* s, \([0-9]*\) steps to endTime.*/\1/p' "$log" | head -n 1)
    particles=$(sed -n 's/^.*steps to endTime [^,]*, \([0-9]*\) particles.*/\1/p' "$log" | head -n 1)
    rate=$(grep -E 'Step [0-9]+/' "$log" | tail -n 1 | sed -n 's/.* \([0-9.e+-]*\) particle-steps\/s.*/\1/p')
    stepEnd=$(grep -E 'Step [0-9]+/' "$log" | tail -n 1 | sed -n 's/.*Step \([0-9]*\)\/.*/\1/p')
    tEnd=$(grep -E 'Step [0-9]+/' "$log" | tail -n 1 | sed -n 's/.*  time \([^ ]*\) .*/\1/p')
    reason=-; where=-
    msg=$(grep -m 1 "went unstable at step" "$log")
    if [ -n "$msg" ]; then
        stepEnd=$(sed -n 's/.*went unstable at step \([0-9]*\), time \([^:]*\):.*/\1/p' <<< "$msg")
        tEnd=$(sed -n 's/.*went unstable at step \([0-9]*\), time \([^:]*\):.*/\2/p' <<< "$msg")
        where=$(sed -n 's/.*went unstable at step [0-9]*, time [^:]*: \([a-zA-Z]*\)[^(]* at (\([^)]*\)).*/\1@(\2)/p' <<< "$msg" | tr ' ' '_')
        case "$msg" in
            *"rho/rho0 - 1"*) reason=density ;;
            *"a NaN"*) reason=NaN ;;
            *"tensile"*) reason=cavitation ;;
            *"> cs"*) reason=speed ;;
            *) reason=other ;;
        esac
    fi
    if [ "$rc" = 0 ]; then outcome=stable
    elif [ "$rc" = 124 ]; then outcome=budget
    elif [ "$rc" = 137 ]; then outcome=hang
    elif [ "$rc" -gt 128 ]; then outcome=crash
    elif [ -n "$msg" ]; then outcome=unstable
    else outcome=error; reason=$(awk '/FATAL/ { getline; print; exit }' "$log" | cut -c1-120 | tr ' ' '_'); reason=${reason:-rc$rc}
    fi
    [ "$outcome" = stable ] && grep -q "Stop requested" "$log" && outcome=budget
    last=$(stabLatestTime "$dir")
    if [ "$last" != none ]; then
        if "$stabBin/gcsphCheckParticles" -case "$dir" -noBanner -time "$last" > "$dir/log.readBack" 2>&1 &&
           grep -q "Operator check of time $last" "$dir/log.readBack"; then readBack=ok; else readBack=failed; fi
    fi
    clean=no
    local temporaries
    temporaries=$(find "$dir" -maxdepth 1 -name '.*.tmp-*' | wc -l)
    case "$outcome" in
        stable) [ "$temporaries" = 0 ] && clean=yes ;;
        unstable) [ "$temporaries" = 0 ] && [ "$readBack" = ok ] && clean=yes ;;
        budget) [ "$temporaries" = 0 ] && [ "$readBack" = ok ] && clean=yes ;;
    esac
    [ "$outcome" = stable ] && [ "$readBack" != ok ] && clean=no
    echo "outcome=$outcome"; echo "clean=$clean"; echo "rc=$rc"; echo "wall=$wall"
    echo "steps=${steps:--}"; echo "stepEnd=${stepEnd:--}"; echo "tEnd=${tEnd:--}"
    echo "reason=$reason"; echo "where=${where:--}"; echo "rate=${rate:--}"; echo "particles=${particles:--}"
    echo "lastGood=$last"; echo "readBack=$readBack"
    stabDiagnostics "$dir"
}

# Growth of max|rho/rho0 - 1| and of the kinetic energy over the writes of
# postProcessing/diagnostics/0/diagnostics.dat (columns: time kineticEnergy maxU
# minRho/rho0 maxRho/rho0 fallbacksB fallbacksBhat boundaryFallbacks guardInterventions
# meanRho/rho0; older runs' files lack the last column).
stabDiagnostics() { # dir
    local dat=$1/postProcessing/diagnostics/0/diagnostics.dat
    if [ ! -f "$dat" ]; then
        printf 'densErr0=-\ndensErrEnd=-\ndensRate=-\nke0=-\nkeEnd=-\nkeRate=-\nguard=-\nwrites=0\n'; return
    fi
    awk '!/^#/ && NF >= 9 {
            n++; t[n] = $1; k[n] = $2
            a = $4 - 1; if (a < 0) a = -a; b = $5 - 1; if (b < 0) b = -b; e[n] = a > b ? a : b
            g = $9 }
         function rate(v,   i, m, sx, sy, sxx, sxy, x, y, c) {
            # least squares of log v over t, writes in the second half of the run
            c = 0
            for (i = 1; i <= n; ++i) if (t[i] >= t[n] / 2 && v[i] > 0) {
                x = t[i]; y = log(v[i]); sx += x; sy += y; sxx += x * x; sxy += x * y; c++ }
            if (c < 2 || c * sxx - sx * sx <= 0) return "-"
            return sprintf("%.4g", (c * sxy - sx * sy) / (c * sxx - sx * sx))
         }
         END {
            if (n == 0) { printf "densErr0=-\ndensErrEnd=-\ndensRate=-\nke0=-\nkeEnd=-\nkeRate=-\nguard=-\nwrites=0\n"; exit }
            printf "densErr0=%.4g\ndensErrEnd=%.4g\ndensRate=%s\n", e[1], e[n], rate(e)
            printf "ke0=%.6g\nkeEnd=%.6g\nkeRate=%s\nguard=%s\nwrites=%d\n", k[1], k[n], rate(k), g, n }' "$dat"
}

# The value of KEY in a record file.
stabField() { sed -n "s/^$2=//p" "$1" | head -n 1; }
