#!/usr/bin/env bash
# The image files the reference scenes read (image_map), made at test time
# with OpenImageIO's oiiotool (Debian's openimageio-tools), so no image is
# committed: tests/scenes/make_images.sh WORK_FOLDER (writes WORK_FOLDER/images/)
set -euo pipefail
out="$1/images"
mkdir -p "$out"
cd "$out"
# A 4 x 4 checker of orange and blue, 32 pixels square (TGA).
oiiotool --pattern checker:width=8:height=8:color1=0.9,0.5,0.1:color2=0.1,0.2,0.8 32x32 3 -d uint8 -o checker.tga
# A horizontal ramp from dark red to light cyan (JPEG, sRGB).
oiiotool --pattern fill:left=0.3,0.05,0.05:right=0.6,0.95,0.95 32x32 3 -d uint8 -o ramp.jpg
# The same ramp in linear half floats (EXR), 32 x 16.
oiiotool --pattern fill:left=0.05,0.01,0.01:right=0.3,0.9,0.9 32x16 3 -d half -o ramp.exr
# A green and white checker whose alpha falls from opaque at the top to
# clear at the bottom (PNG with alpha).
oiiotool --pattern checker:width=4:height=4:color1=0.2,0.8,0.3,1:color2=1,1,1,1 32x32 4 \
  --pattern fill:top=1,1,1,1:bottom=1,1,1,0 32x32 4 --mul -d uint8 -o alpha.png
# Height fields: a 16-bit grey saddle (grey x 65535) and an 8-bit colour
# ramp whose red is the high byte and green the low (POV-Ray's
# image_height_at), 48 x 40.
oiiotool --pattern fill:topleft=0.1:topright=0.9:bottomleft=0.7:bottomright=0.2 48x40 1 -d uint16 -o saddle16.png
oiiotool --pattern fill:topleft=0.2,0.9,0:topright=0.8,0.1,0:bottomleft=0.5,0.5,0:bottomright=0.3,0.7,0 48x40 3 -d uint8 -o bytes.png
# A material_map's numbers in the red channel of an RGB PNG (no palette):
# a checker of red 1/255 and 5/255, so texture 1 and texture 5 (past the
# end of a list of three: 5 modulo 3).
oiiotool --pattern checker:width=8:height=8:color1=0.0039215686,0,0:color2=0.0196078431,0,0 32x32 3 -d uint8 -o numbers.png
