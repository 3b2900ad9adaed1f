#!/usr/bin/env bash
# Here, after a device call of tests/gpu/tutorialRuns.sh: unpacks each archive of DIR
# (<run>.tar.gz: dkt, multiParticle_spheres, multiParticle_rings, ...) into a copy of its
# tutorial under DEST (default /tmp/gcsph-tutorial-runs) and runs the tutorial's own
# post-processing there: dkt's ./dktPhases and ./plotDkt, multiParticle's ./descent and
# ./snapshots (from the slabs the run sent back, at the times it reached). Prints each
# run's wall time and results; the plots land in DEST/<run>/.
# Usage: tests/gpu/unpackTutorialRuns.sh DIR [DEST]
set -uo pipefail
[ $# -ge 1 ] || { echo "usage: tests/gpu/unpackTutorialRuns.sh DIR [DEST]" >&2; exit 1; }
src=$(cd "$1" && pwd) || exit 1
dest=${2:-/tmp/gcsph-tutorial-runs}
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/etc/bashrc"
mkdir -p "$dest"
status=0
for archive in "$src"/*.tar.gz; do
    [ -f "$archive" ] || continue
    name=$(basename "$archive" .tar.gz)
    tutorial=${name%%_*}
    case=""
    [ "$tutorial" != "$name" ] && case=${name#*_}
    [ -d "$root/tutorials/$tutorial" ] || { echo "unpackTutorialRuns: no tutorial for $archive" >&2; status=1; continue; }
    out=$dest/$name
    rm -rf "$out" && cp -r "$root/tutorials/$tutorial" "$out" && tar xzf "$archive" -C "$out" || { status=1; continue; }
    echo "== $name: $(cat "$out/log.wall" 2>/dev/null)"
    (
        cd "$out" || exit 1
        case "$tutorial" in
            dkt)
                ./dktPhases > log.dktPhases && cat log.dktPhases
                ./plotDkt
                ;;
            multiParticle)
                ./descent $case
                times=""
                for t in 0.175 0.35 0.525 0.7; do [ -f "$case/postProcessing/sample/$t/midPlane.xy" ] && times="$times $t"; done
                if [ -n "$times" ]; then ./snapshots -times "${times# }" $case; else echo "no snapshot slabs"; fi
                ;;
            *) tail -n 5 log.Allrun ;;
        esac
    ) || status=1
done
exit $status
