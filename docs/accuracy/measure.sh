#!/bin/sh
# The measurements of docs/accuracy.md: each scene's sweep, with POV-Ray's
# curves where the scene is POV-Ray's language. Usage:
#   docs/accuracy/measure.sh [build/vermeer] [output folder]
# Each sweep's folder holds sweep.csv, sweep.svg, sweep.png and index.html;
# the SVGs in docs/accuracy/ are copies of these.
set -e
VERMEER=${1:-build/vermeer}
OUT=${2:-/tmp/vermeer-accuracy}
HERE=$(cd "$(dirname "$0")/../.." && pwd)
SCENES=$HERE/examples/scenes
EXAMPLES=/usr/share/doc/povray/examples
SIZE="+W160 +H120"
COMMON="$SIZE --threads 2 --repeat 2"
mkdir -p "$OUT"
sweep() { name=$1; shift; echo "== $name"; "$VERMEER" sweep "$@" $COMMON -o "$OUT/$name"; }

sweep soft_shadows "$SCENES/soft_shadows.pov" --vary spp=1,4,16,64 --vary area=2,3,5,9 --povray
sweep focal_blur "$SCENES/focal_blur.pov" --vary spp=1,4,16 --vary blur=4,8,16,32,64 --povray
sweep glossy "$SCENES/glossy.pov" --vary spp=1,4,16,64 --vary glossy=2,4,8,16,32 --vary depth=1,2,3,5
sweep motion_blur "$SCENES/motion_blur.pov" --vary spp=1,4,16,64 --vary random=1,4,16,64
sweep approximations "$SCENES/approximations.pov" --vary fresnel=schlick,exact --vary spp=1,4,9,16,25 \
  --vary grid=1,4,9,16,25 --vary depth=1,2,3,5,8 --vary bailout=0.1,0.03,0.01,0.003 --povray
sweep arealit1 "$EXAMPLES/lights/arealit1.pov" --vary spp=1,4,16,64 --vary area=2,3,5,9,17 --povray
sweep crystal "$EXAMPLES/interior/crystal.pov" --vary spp=1,4,16,64 --vary depth=1,2,3,4,5 \
  --vary bailout=0.1,0.03,0.01,0.003 --povray
sweep focalblur "$EXAMPLES/camera/focalblur.pov" --vary spp=1,4,16 --vary blur=4,8,16,32,64 --povray
sweep dispersion "$SCENES/dispersion.pov" --vary dispersion=1,2,3,5,7,10,14 --vary spp=1,4,16
