#!/usr/bin/env bash
# Every figure kind, made from fixed seeds: valid SVG 1.1 (xmllint against the W3C DTD), drawn
# by rsvg-convert without a warning, and within a small pixel tolerance of its reviewed
# reference PNG, so that a change in the drawing is seen and reviewed.
#   check_figures.sh PSOPLAN DATA_DIR WORK_DIR          check
#   check_figures.sh PSOPLAN DATA_DIR WORK_DIR --update  write new references (then review them)
set -u
PSOPLAN=$1 DATA=$2 WORK=$3 MODE=${4:-check}
HERE=$(cd "$(dirname "$0")" && pwd)
REF=$HERE/reference
DTD=/usr/share/xml/w3c-sgml-lib/schema/dtd/REC-SVG11-20110816/svg11.dtd
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
fail() { echo "FAIL [figures]: $*" >&2; exit 1; }
[ -f "$DTD" ] || fail "the SVG 1.1 DTD is missing ($DTD: Debian's w3c-sgml-lib; tools/setup.sh installs it)"
# one font on every machine: DejaVu Sans (fonts-dejavu-core) stands in for Helvetica and Arial
cat >fonts.conf <<CONF
<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "fonts.dtd">
<fontconfig><dir>/usr/share/fonts/truetype/dejavu</dir><cachedir>$WORK/fc-cache</cachedir>
<selectfont><rejectfont><glob>*</glob></rejectfont><acceptfont><glob>*/DejaVuSans.ttf</glob><glob>*/DejaVuSans-Bold.ttf</glob></acceptfont></selectfont>
<match target="pattern"><edit name="family" mode="assign" binding="strong"><string>DejaVu Sans</string></edit></match></fontconfig>
CONF
export FONTCONFIG_FILE=$WORK/fonts.conf
# Debian's python3, which has python3-pil (another python3 on PATH may not)
FAST="--particles 40 --iterations 20 --waypoints 20"
run() { "$@" >/dev/null 2>err.txt || { cat err.txt >&2; fail "exit $?: $*"; }; }

# the figure kinds
run "$PSOPLAN" plan "$DATA/env1.json" --planner paper $FAST --svg path.svg --wkt paper.wkt --show-grid --units m
run "$PSOPLAN" plan "$DATA/env1.json" --planner pso --smoothness-weight 0.3 --wkt pso.wkt
run "$PSOPLAN" plan "$DATA/env1.json" --planner visibility --wkt visibility.wkt
run "$PSOPLAN" render "$DATA/env1.json" --path paper.wkt:paper --path pso.wkt:"pso (smooth)" --path visibility.wkt \
  --svg multi_85mm.svg --width 85mm --title "env1: three planners"
run "$PSOPLAN" render "$DATA/env1.json" --path paper.wkt:paper --path pso.wkt:pso --svg crop_grayscale.svg \
  --crop --palette grayscale --no-title --width 480
# at the sizes of a paper: 85 x 50 mm (the legend beside), 170 x 80 mm (centred), a crop 600 px
# wide (widened to fill it), a 60-character title and label at 85 mm (wrapped, not cut)
run "$PSOPLAN" plan "$DATA/env4.json" --svg size_85x50mm.svg --width 85mm --height 50mm --title "env4 (85 x 50 mm)"
run "$PSOPLAN" plan "$DATA/env4.json" --svg size_170x80mm.svg --width 170mm --height 80mm
run "$PSOPLAN" render "$DATA/env1.json" --path paper.wkt:paper --path pso.wkt:pso --svg crop_600px.svg --crop --width 600px
run "$PSOPLAN" render "$DATA/env1.json" --path pso.wkt:"pso with a smoothness weight of 0.3, the smoothest path found" \
  --path visibility.wkt --svg long_text_85mm.svg --width 85mm --title "env1 at 85 mm: three planners compared on the same map, seed"
grep -q . err.txt && { cat err.txt >&2; fail "a 60-character title and label at 85 mm warned"; }
run "$PSOPLAN" plan "$DATA/env2.json" --planner pso --clearance-weight 5 --iterations 40 --seeds 1-6 \
  --convergence-svg convergence_seeds.svg
run "$PSOPLAN" plan "$DATA/env2.json" --planner paper $FAST --convergence-svg convergence_paper_log.svg --convergence-log
run "$PSOPLAN" plan "$DATA/env1.json" --planner pso --convergence-svg convergence_flat.svg
run "$PSOPLAN" plan "$DATA/env1.json" --planner paper $FAST --swarm-strip swarm_strip_paper.svg --swarm-svg swarm_animation_paper.svg
run "$PSOPLAN" plan "$DATA/env2.json" --planner pso --clearance-weight 5 --iterations 30 --swarm-strip swarm_strip_pso.svg \
  --swarm-svg swarm_animation_pso.svg
grep -q '<animate ' swarm_animation_pso.svg || fail "the swarm animation does not animate"
# moving obstacles: the animation (rsvg-convert draws t = 0), the instants, the scene at t = 5
run "$PSOPLAN" plan "$DATA/moving_crossing.json" --planner sipp --wkt moving.wkt --svg motion_plan.svg --animation-svg motion_animation.svg \
  --instants-svg motion_instants.svg
run "$PSOPLAN" render "$DATA/moving_crossing.json" --path moving.wkt:sipp --time 5 --svg motion_at_5s.svg
grep -q '<animateTransform ' motion_animation.svg || fail "the motion animation does not animate"

status=0
for svg in *.svg; do
  name=${svg%.svg}
  xmllint --noout --dtdvalid "$DTD" "$svg" 2>xml.txt || { cat xml.txt >&2; fail "$svg is not valid SVG 1.1"; }
  rsvg-convert "$svg" -o "$name.png" 2>rsvg.txt || fail "rsvg-convert cannot draw $svg"
  [ -s rsvg.txt ] && { cat rsvg.txt >&2; fail "rsvg-convert warns on $svg"; }
  if [ "$MODE" = --update ]; then
    cp "$name.png" "$REF/$name.png" && echo "updated $REF/$name.png"
  elif [ ! -f "$REF/$name.png" ]; then
    echo "FAIL [figures]: no reference for $name (run with --update, then review it)" >&2; status=1
  else
    /usr/bin/python3 "$HERE/compare_png.py" "$REF/$name.png" "$name.png" "$name.diff.png" || {
      echo "FAIL [figures]: $svg changed: review $WORK/$name.png against $REF/$name.png ($WORK/$name.diff.png marks what differs)" >&2
      status=1; }
  fi
done
[ $status = 0 ] && echo "ok [figures]: $(ls *.svg | wc -l) figures valid, drawn without warnings, as reviewed"
exit $status
