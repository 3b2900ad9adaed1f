#!/usr/bin/env bash
# The adversarial scenes of issue 8: each must either run to its end or stop with
# the instability message of NUMERICS.md "Diagnostics" and an intact last good time folder
# (read back with gcsphCheckParticles); never a hang (each run is under `timeout`), never a
# crash (a signal's exit status), never a temporary or unreadable time folder.
#
#   lidTenfold      the cavity whose lid starts at 10 x its design speed (U = 10 m/s = cs:
#                   cs and the time step (24) stay those of the design speed 1 m/s)
#   packedRegion    the cavity with a region 0.2 x 0.2 (through the depth) at the centre
#                   packed at 0.5 delta0 (system/particleDict fluidRegions packing 2: 8
#                   particles of mass rho0 delta0^3 per lattice cell, geometry/BoxLattice.hpp)
#   bodyAtSoundSpeed  tests/applications/sphereInBox (a sphere R = 3 mm in a closed 12 mm
#                   box, delta0 = 1 mm) with the sphere started at cs = 4 m/s along +x
#   bodyInCorner    the same sphere released at rest in the corner (0 0 0), the fluid gap
#                   delta0/2 from the three walls, gravity (-1 -1 -1) 9.81/sqrt(3) into it
#   bodyTouchingWall  the same sphere started at rest as close to the floor as the mesher
#                   allows (the fluid gap delta0/2: nearer is an error naming the solidsDict
#                   line), with DEM contact (e 0.5, t_c 2 ms, mu 0.3): it drops onto the
#                   floor within 10 ms and rests there in contact
#   bodiesInContact two spheres R = 2 mm touching at the start, the second pressing on the
#                   first at 0.1 m/s, with the same contact
#
# Usage: tests/stability/adversarialScenes.sh [-bin DIR] [-backend B] [-steps N] [-budget S]
#            [-scenes LIST] [-out DIR] [-quick]
#   -steps N   steps per scene (default 2000; -quick 150); -budget S per scene (default 600;
#              -quick 120); -scenes comma-separated (default all six); -out: each scene's
#              record and logs (default $OUT, else build/stability/scenes); -quick: the cavity
#              at delta0 = 0.1.
# Prints one line per scene and exits 1 when a scene did not end cleanly. Sourced (by
# quickStability.sh), it only defines the scene functions: scene_<name> DIR DELTA0 prepares
# and fills a scene in DIR.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source "$here/stabilityFunctions.sh"

sceneNames="lidTenfold packedRegion bodyAtSoundSpeed bodyInCorner bodyTouchingWall bodiesInContact"

scene_lidTenfold() { # dir delta0 (cavity)
    stabPrepare cavity "$1" "$2" && stabSet "$1" yMax/U "(10 0 0)" && stabFill cavity "$1"
}

scene_packedRegion() { # dir delta0 (cavity)
    stabPrepare cavity "$1" "$2" || return 1
    local B
    B=$(awk -v d="$2" 'BEGIN { n = int(0.1 / d + 0.5); if (n < 6) n = 6; printf "%.12g", n * d }')
    # The cavity cut into five boxes: the packed centre and four around it (regions must
    # not overlap). 0.4 and 0.6 lie on lattice planes for delta0 = 0.1, 0.05, 0.02, ...
    cat > "$1/system/particleDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; location "system"; object particleDict; }
// tests/stability/adversarialScenes.sh packedRegion: the cavity with its centre packed at
// 0.5 delta0 (packing 2).
domain { min (0 0 0); max (1 1 $B); }
delta0 $2;
fluidRegions
{
    packed { type box; min (0.4 0.4 0); max (0.6 0.6 $B); packing 2; }
    left   { type box; min (0 0 0);     max (0.4 1 $B); }
    right  { type box; min (0.6 0 0);   max (1 1 $B); }
    below  { type box; min (0.4 0 0);   max (0.6 0.4 $B); }
    above  { type box; min (0.4 0.6 0); max (0.6 1 $B); }
}
EOF
    stabFill cavity "$1"
}

sphereScene() { # dir: tests/applications/sphereInBox, deltaT from (24) with U_max = cs
    rm -rf "$1" && cp -r "$stabRoot/tests/applications/sphereInBox" "$1" || return 1
    stabSet "$1" deltaT auto && stabSet "$1" expectedMaxSpeed 4
}
sphereFill() {
    "$stabBin/gcsphMeshSolids" -case "$1" -noBanner > "$1/log.gcsphMeshSolids" 2>&1 &&
        "$stabBin/gcsphFillFluid" -case "$1" -noBanner > "$1/log.gcsphFillFluid" 2>&1
}

scene_bodyAtSoundSpeed() { # dir (delta0 of the box case)
    sphereScene "$1" && stabSet "$1" bodies/ball/velocity "(4 0 0)" && sphereFill "$1"
}

scene_bodyInCorner() {
    sphereScene "$1" && stabSet "$1" bodies/ball/position "(0.0035 0.0035 0.0035)" &&
        stabSet "$1" bodies/ball/angularVelocity "(0 0 0)" && stabSet "$1" gravity "(-5.66381 -5.66381 -5.66381)" &&
        sphereFill "$1"
}

# Contact on (constant/solidsDict's contact block): e 0.5, t_c 2 ms (80 steps of (24)), mu 0.3.
contactOn() {
    printf 'contact { default { restitution 0.5; contactTime 2e-3; friction 0.3; } }\n' >> "$1/constant/solidsDict"
}

scene_bodyTouchingWall() {
    sphereScene "$1" && stabSet "$1" bodies/ball/position "(0.006 0.0035 0.006)" &&
        stabSet "$1" bodies/ball/angularVelocity "(0 0 0)" && contactOn "$1" && sphereFill "$1"
}

scene_bodiesInContact() {
    sphereScene "$1" || return 1
    cat > "$1/constant/solidsDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; location "constant"; object solidsDict; }
// tests/stability/adversarialScenes.sh bodiesInContact: two spheres touching at the start,
// the second pressing on the first at 0.1 m/s.
gravity (0 -9.81 0);
bodies
{
    left  { shape { type sphere; radius 2e-3; } density 2000; position (0.004 0.006 0.006); }
    right { shape { type sphere; radius 2e-3; } density 2000; position (0.008 0.006 0.006); velocity (-0.1 0 0); }
}
EOF
    contactOn "$1" && sphereFill "$1"
}

# Runs one scene: record in OUT/NAME/record, its logs beside it; prints a line.
runScene() { # name work out steps budget backend delta0
    local name=$1 dir=$2/$1 rec=$3/$1
    mkdir -p "$rec"
    if ! scene_"$name" "$dir" "$7" > "$rec/prepare.log" 2>&1; then
        cat "$dir"/log.gcsph* >> "$rec/prepare.log" 2>/dev/null
        printf 'outcome=error\nclean=no\nreason=pre-processing\n' > "$rec/record"
    else
        # Writes every tenth of the run: a failure leaves a last good time folder after 0.
        stabSetTarget "$dir" "$4" 10 >> "$rec/prepare.log" 2>&1
        stabSolve "$dir" "$5" "$6"
        stabClassify "$dir" > "$rec/record"
    fi
    for f in log.gcsphFillFluid log.gcsphMeshSolids log.gcsphSolve log.readBack postProcessing/diagnostics/0/diagnostics.dat; do
        [ -f "$dir/$f" ] && cp "$dir/$f" "$rec/"
    done
    printf '%-17s %-8s clean %-3s step %s/%s t %s %s %s, last time %s (read back: %s), %s s\n' "$name" \
        "$(stabField "$rec/record" outcome)" "$(stabField "$rec/record" clean)" "$(stabField "$rec/record" stepEnd)" \
        "$(stabField "$rec/record" steps)" "$(stabField "$rec/record" tEnd)" "$(stabField "$rec/record" reason)" \
        "$(stabField "$rec/record" where)" "$(stabField "$rec/record" lastGood)" "$(stabField "$rec/record" readBack)" \
        "$(stabField "$rec/record" wall)"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    set -uo pipefail
    binDir="" backend=cpu steps="" budget="" scenes=$sceneNames out=${OUT:-$stabRoot/build/stability/scenes} quick=no
    while [ $# -gt 0 ]; do
        case "$1" in
            -bin) binDir=$2; shift ;;
            -backend) backend=$2; shift ;;
            -steps) steps=$2; shift ;;
            -budget) budget=$2; shift ;;
            -scenes) scenes=${2//,/ }; shift ;;
            -out) out=$2; shift ;;
            -quick) quick=yes ;;
            -help|--help|-h) sed -n '2,26p' "$0"; exit 0 ;;
            *) echo "adversarialScenes: unknown option $1" >&2; exit 2 ;;
        esac
        shift
    done
    if [ $quick = yes ]; then steps=${steps:-150}; budget=${budget:-120}; delta0=0.1; else delta0=0.02; fi
    steps=${steps:-2000}; budget=${budget:-600}
    stabFindBin "$binDir" || exit 2
    work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
    mkdir -p "$out"
    failed=0
    for s in $scenes; do
        declare -F "scene_$s" > /dev/null || { echo "adversarialScenes: unknown scene '$s' ($sceneNames)" >&2; exit 2; }
        runScene "$s" "$work" "$out" "$steps" "$budget" "$backend" "$delta0"
        [ "$(stabField "$out/$s/record" clean)" = yes ] || failed=$((failed + 1))
    done
    echo "adversarialScenes: $failed scene(s) did not end cleanly; records in $out"
    [ $failed -eq 0 ]
fi
