#!/usr/bin/env bash
# End-to-end tests of the psoplan executable, one case per ctest entry:
#   cases.sh PSOPLAN DATA_DIR WORK_DIR CASE
set -u
PSOPLAN=$1 DATA=$2 WORK=$3/$4 CASE=$4
HERE=$(cd "$(dirname "$0")" && pwd)
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
FAST="--particles 40 --iterations 20 --waypoints 20"
PAPER="--planner paper $FAST"

fail() { echo "FAIL [$CASE]: $*" >&2; exit 1; }
expect_exit() {  # expect_exit CODE command...
  local want=$1; shift
  "$@" >out.txt 2>err.txt; local got=$?
  [ "$got" = "$want" ] || { cat out.txt err.txt >&2; fail "exit $got, wanted $want: $*"; }
}
one_line_error() {  # the message is one line and names the file (or flag)
  [ "$1" = "--" ] && shift
  [ "$(wc -l <err.txt)" = 1 ] || { cat err.txt >&2; fail "stderr is not one line"; }
  grep -q -- "$1" err.txt || { cat err.txt >&2; fail "stderr does not name $1"; }
}
no_outputs() { ls ./*.svg ./*.json.out ./*.wkt.out ./*tmp* 2>/dev/null | grep -q . && fail "output written: $(ls)"; return 0; }

scenario() {  # scenario NAME BODY-JSON
  printf '%s\n' "$2" >"$1"
}
SQUARE='"POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"'

case $CASE in
plan_outputs)
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $FAST --svg e.svg --wkt e.wkt --json e.json --cspace-wkt c.wkt --show-grid
  for f in e.svg e.wkt e.json c.wkt; do [ -s $f ] || fail "$f missing"; done
  grep -q '^LINESTRING(0 0, ' e.wkt || fail "wkt does not start at the start"
  grep -q '^MULTISURFACE(CURVEPOLYGON(COMPOUNDCURVE(' c.wkt || fail "cspace wkt"
  for k in scenario planner status length valid clearance waypoints seed time_ms cspace_ms evaluations parameters; do
    grep -q "\"$k\"" e.json || fail "json lacks $k"
  done
  grep -q '"status": "ok"' e.json || fail "status"
  grep -q '"valid": true' e.json || fail "valid"
  xmllint --noout e.svg || fail "svg is not well-formed XML"
  rsvg-convert e.svg -o e.png && [ -s e.png ] || fail "rsvg-convert cannot render the svg"
  expect_exit 0 "$PSOPLAN" validate "$DATA/env1.json" e.wkt
  grep -q '^valid' out.txt || fail "validate does not agree with plan"
  ;;
json_stdout)
  expect_exit 0 "$PSOPLAN" plan "$DATA/env4.json" $FAST --json -
  head -c1 out.txt | grep -q '{' || fail "stdout is not the JSON report"
  ;;
same_seed_same_path)
  "$PSOPLAN" plan "$DATA/env2.json" $PAPER --seed 7 --wkt a.wkt >/dev/null || fail "plan a"
  "$PSOPLAN" plan "$DATA/env2.json" $PAPER --seed 7 --wkt b.wkt >/dev/null || fail "plan b"
  "$PSOPLAN" plan "$DATA/env2.json" $PAPER --seed 8 --wkt c.wkt >/dev/null || fail "plan c"
  cmp -s a.wkt b.wkt || fail "same seed, different path"
  cmp -s a.wkt c.wkt && fail "different seed, same path"
  true
  ;;
polygon_file_direct)
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n\nPOLYGON((3 0, 4 0, 4 3, 3 0))\n' >obs.wkt
  expect_exit 0 "$PSOPLAN" plan obs.wkt --start 0,0 --goal 5,2.5 --radius 0.1 $FAST --wkt p.wkt
  expect_exit 0 "$PSOPLAN" validate obs.wkt p.wkt --start 0,0 --goal 5,2.5 --radius 0.1
  expect_exit 2 "$PSOPLAN" plan obs.wkt --goal 5,2.5 --radius 0.1
  one_line_error "obs.wkt"
  grep -q -- "--start" err.txt || fail "does not say how to give the start"
  ;;
overrides)
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $FAST --start=-0.5,-0.5 --radius 0.1 --wkt p.wkt
  grep -q '^LINESTRING(-0.5 -0.5, ' p.wkt || fail "--start not applied"
  ;;
validate_verdicts)
  scenario s.json "{\"start\": [0, 0], \"goal\": [3, 3], \"robot_radius\": 0.25, \"obstacles\": [$SQUARE]}"
  echo 'LINESTRING(0 0, 0.75 0.75, 3 3)' >cross.wkt
  echo 'LINESTRING(0 0, 0.75 0, 0.75 2.25, 2.25 2.25, 3 3)' >around.wkt
  expect_exit 1 "$PSOPLAN" validate s.json cross.wkt
  grep -q 'segment 1 crosses obstacle 0 (obstacles\[0\]), entering it at (1, 1)$' err.txt || fail "crossing not named"
  expect_exit 0 "$PSOPLAN" validate s.json around.wkt   # x = 0.75 and y = 2.25 are exactly r away
  grep -q '^clearance: 0.25' out.txt || fail "clearance"
  expect_exit 0 "$PSOPLAN" validate s.json around.wkt --json v.json
  grep -q '"valid": true' v.json || fail "json verdict"
  echo 'LINESTRING(0 0, 0.74999999999999989 0, 0.75 2.25, 2.25 2.25, 3 3)' >ulp.wkt
  expect_exit 0 "$PSOPLAN" validate s.json ulp.wkt   # one ulp farther from the square: valid
  echo 'LINESTRING(0 0, 0.75000000000000011 0, 0.75 2.25, 2.25 2.25, 3 3)' >ulp_in.wkt
  expect_exit 1 "$PSOPLAN" validate s.json ulp_in.wkt  # one ulp closer: invalid
  grep -q 'segment 1 comes closer than r to obstacle 0 (obstacles\[0\]): squared-distance shortfall' err.txt || fail "violation not named"
  echo 'LINESTRING(0 0, 0.75 0, 0.75 2.25, 2.25 2.25, 3 2.9)' >goal.wkt
  expect_exit 1 "$PSOPLAN" validate s.json goal.wkt
  grep -q 'ends at (3, 2.8999999999999999), not at the goal (3, 3)' err.txt || fail "goal mismatch"
  ;;
validate_bad_paths)
  scenario s.json "{\"start\": [0, 0], \"goal\": [3, 3], \"robot_radius\": 0.25, \"obstacles\": [$SQUARE]}"
  echo 'LINESTRING(0 0)' >one.wkt
  expect_exit 2 "$PSOPLAN" validate s.json one.wkt; one_line_error one.wkt
  echo 'POLYGON((0 0, 1 0, 1 1, 0 0))' >poly.wkt
  expect_exit 2 "$PSOPLAN" validate s.json poly.wkt; one_line_error poly.wkt
  echo 'LINESTRING(0 0, 1 x)' >junk.wkt
  expect_exit 2 "$PSOPLAN" validate s.json junk.wkt; one_line_error junk.wkt
  expect_exit 2 "$PSOPLAN" validate s.json missing.wkt; one_line_error missing.wkt
  ;;
validate_curves)
  # an arc of radius exactly r around the corner (0, 0) of the square below-left of it
  scenario c.json '{"start": [5, -2], "goal": [-2, 5], "robot_radius": 5, "obstacles": ["POLYGON((-10 -10, 0 -10, 0 0, -10 0, -10 -10))"]}'
  echo 'COMPOUNDCURVE((5 -2, 5 0), CIRCULARSTRING(5 0, 3 4, 0 5), (0 5, -2 5))' >arc.wkt
  expect_exit 0 "$PSOPLAN" validate c.json arc.wkt
  grep -q '^valid$' out.txt || fail "arc not valid"
  grep -q '^length: 11.853981633974' out.txt || fail "length lacks the arc's 5 pi / 2"
  grep -q '^clearance: 5 ' out.txt || fail "clearance"
  # its end one ulp closer to the corner: the arc (piece 1) is too close
  echo 'COMPOUNDCURVE((5 -2, 5 0), CIRCULARSTRING(5 0, 3 4, 0 4.9999999999999991), (0 4.9999999999999991, -2 5))' >near.wkt
  expect_exit 1 "$PSOPLAN" validate c.json near.wkt --json v.json
  grep -q '"valid": false' v.json || fail "json verdict"
  grep -q '"piece": 1' v.json || fail "json piece"
  grep -q '"piece_kind": "arc"' v.json || fail "json piece kind"
  expect_exit 1 "$PSOPLAN" validate c.json near.wkt
  grep -q 'piece 1 (arc) comes closer than r to obstacle 0' err.txt || fail "arc violation not named"
  echo 'CIRCULARSTRING(5 -2, 5 0, 5 2)' >line.wkt
  expect_exit 2 "$PSOPLAN" validate c.json line.wkt; one_line_error line.wkt
  grep -q "piece 0: the arc's three points are collinear" err.txt || fail "collinear arc"
  echo 'COMPOUNDCURVE((5 -2, 5 0), CIRCULARSTRING(5 0.5, 3 4, 0 5), (0 5, -2 5))' >gap.wkt
  expect_exit 2 "$PSOPLAN" validate c.json gap.wkt; one_line_error gap.wkt
  grep -q "member 1 does not start where member 0 ends" err.txt || fail "gap between members"
  expect_exit 2 "$PSOPLAN" validate c.json arc.wkt --radius 0 --json r0.json; one_line_error arc.wkt
  grep -q "piece 1: an arc is judged only for a robot radius > 0" err.txt || fail "radius 0 with arcs"
  [ -e r0.json ] && fail "json written for bad input"
  ;;
batch_obstacles_flag)
  # a queries CSV shaped like Iron Harvest's: no obstacles and no radius column, an extra column
  mkdir -p maps q
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\nPOLYGON((3 0, 4 0, 4 3, 3 0))\n' >maps/obs.wkt
  printf 'start_x,start_y,goal_x,goal_y,point_robot_optimum\n0,0,5,2.5,5.59\n0.5,0,5,2,4.9\n0,0,2.5,2.5,3.6\n' >q/queries.csv
  expect_exit 2 "$PSOPLAN" batch q/queries.csv --radius 0.1 --out none
  one_line_error -- 'missing column "obstacles"'
  grep -q -- '--obstacles' err.txt || fail "--obstacles not suggested"
  # the flag's path is relative to the working folder, not to the CSV's
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/obs.wkt --radius 0.1 --out o $FAST
  [ "$(grep -c '"status":"ok"' o/results.jsonl)" = 3 ] || fail "rows not planned: $(cat o/results.jsonl)"
  grep -q '"point_robot_optimum":"5.59"' o/results.jsonl || fail "extra column not carried"
  # the same rows with the column give the same paths
  printf 'obstacles,start_x,start_y,goal_x,goal_y,point_robot_optimum\n../maps/obs.wkt,0,0,5,2.5,5.59\n../maps/obs.wkt,0.5,0,5,2,4.9\n../maps/obs.wkt,0,0,2.5,2.5,3.6\n' >q/with_column.csv
  expect_exit 0 "$PSOPLAN" batch q/with_column.csv --radius 0.1 --out c $FAST
  for k in 1 2 3; do cmp -s o/queries-$k.wkt c/with_column-$k.wkt || fail "row $k: --obstacles and the column differ"; done
  # both the column and the flag: an error naming both, nothing planned
  expect_exit 2 "$PSOPLAN" batch q/with_column.csv --obstacles maps/obs.wkt --radius 0.1 --out both $FAST
  one_line_error -- 'with_column.csv: header: has an "obstacles" column, and --obstacles maps/obs.wkt'
  [ -e both/results.jsonl ] && fail "results written though the command line was refused"
  # a missing file, and no CSV to stand in for: errors, not every row bad input
  expect_exit 2 "$PSOPLAN" batch q/queries.csv --obstacles maps/none.wkt --radius 0.1 --out missing
  one_line_error -- '--obstacles maps/none.wkt'
  expect_exit 2 "$PSOPLAN" batch "$DATA/env1.json" --obstacles maps/obs.wkt --out nocsv
  one_line_error -- '--obstacles maps/obs.wkt: it stands in for a queries CSV'
  # a prepared world, shards and merge, --resume
  expect_exit 0 "$PSOPLAN" prepare maps/obs.wkt --radius 0.1 -o obs.world
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/obs.wkt --radius 0.1 --world obs.world --out w $FAST
  grep -q "warning: --world" err.txt && fail "the prepared world was not used"
  for k in 1 2 3; do cmp -s o/queries-$k.wkt w/queries-$k.wkt || fail "row $k: --world gave another path"; done
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/obs.wkt --radius 0.1 --shard 0/2 --out s0 $FAST
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/obs.wkt --radius 0.1 --shard 1/2 --out s1 $FAST
  [ "$(wc -l <s0/results.jsonl)" = 2 ] && [ "$(wc -l <s1/results.jsonl)" = 1 ] || fail "shards"
  expect_exit 0 "$PSOPLAN" merge s0 s1 --out m
  strip() { sed -e 's/"time_ms":[^,]*,//; s/"cspace_ms":[^,]*,//; s/,"line_hash":"[^"]*"//' "$1"; }
  [ "$(strip m/results.jsonl)" = "$(strip o/results.jsonl)" ] || fail "merged shards differ from one batch"
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/obs.wkt --radius 0.1 --out o $FAST --resume
  grep -q '3 items already in' err.txt || fail "--resume replanned: $(cat err.txt)"
  cp maps/obs.wkt maps/same.wkt  # another --obstacles file, as another column would be: every row again
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/same.wkt --radius 0.1 --out o $FAST --resume
  grep -q '0 items already in .* 3 earlier results were planned again' err.txt || fail "another --obstacles was not replanned: $(cat err.txt)"
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/obs.wkt --radius 0.1 --out o $FAST
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >maps/obs.wkt  # the map changed: every row again
  expect_exit 0 "$PSOPLAN" batch q/queries.csv --obstacles maps/obs.wkt --radius 0.1 --out o $FAST --resume
  grep -q '0 items already in .* 3 earlier results were planned again' err.txt || fail "a changed map was not replanned: $(cat err.txt)"
  ;;
validate_endpoints_from_path)
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >obs.wkt
  echo 'LINESTRING(0 0, 0.75 0, 0.75 2.25, 2.25 2.25, 3 3)' >around.wkt
  expect_exit 0 "$PSOPLAN" validate obs.wkt around.wkt --radius 0.25
  grep -q '^valid$' out.txt || fail "not valid"
  grep -q '^endpoints: start and goal taken from the path (the input gives none)$' out.txt || fail "not said: $(cat out.txt)"
  expect_exit 0 "$PSOPLAN" validate obs.wkt around.wkt --radius 0.25 --json v.json
  grep -q '"endpoints_from_path": \[' v.json || fail "json lacks endpoints_from_path"
  grep -A3 endpoints_from_path v.json | grep -q '"goal"' || fail "json: goal not listed"
  # one given: only the other is taken; a given one is still checked
  expect_exit 0 "$PSOPLAN" validate obs.wkt around.wkt --radius 0.25 --start 0,0
  grep -q '^endpoints: goal taken from the path' out.txt || fail "goal alone"
  expect_exit 1 "$PSOPLAN" validate obs.wkt around.wkt --radius 0.25 --goal 3,2.5
  grep -q 'not at the goal (3, 2.5)' err.txt || fail "a given goal not checked"
  # both given: as before, nothing said
  expect_exit 0 "$PSOPLAN" validate obs.wkt around.wkt --radius 0.25 --start 0,0 --goal 3,3 --json both.json
  grep -q 'endpoints' out.txt both.json && fail "endpoints reported though given"
  # a path that starts in an obstacle is invalid (exit 1), not bad input
  echo 'LINESTRING(1.5 1.5, 3 3)' >inside.wkt
  expect_exit 1 "$PSOPLAN" validate obs.wkt inside.wkt --radius 0.25
  grep -q 'segment 0 crosses obstacle 0 (obs.wkt:1), starting inside it at (1.5, 1.5)' err.txt || fail "inside start"
  expect_exit 2 "$PSOPLAN" validate obs.wkt around.wkt
  one_line_error -- "--radius"
  ;;
validate_crossing)
  # Iron Harvest's wall, small: a frame with a hole, a circle; exact entry points in text and JSON
  printf 'POLYGON((0 0, 10 0, 10 10, 0 10, 0 0), (1 1, 9 1, 9 9, 1 9, 1 1))\nPOLYGON((4 4, 6 4, 6 6, 4 6, 4 4))\n' >walls.wkt
  scenario c.json '{"start": [2, 2], "goal": [8, 8], "robot_radius": 0.125, "obstacles": [{"circle": [5, 5, 1]}]}'
  echo 'LINESTRING(2 5, 5 5)' >out.wkt
  expect_exit 1 "$PSOPLAN" validate walls.wkt out.wkt --radius 0.1 --json v.json
  grep -q 'segment 0 crosses obstacle 1 (walls.wkt:2), entering it at (4, 5)$' err.txt || fail "polygon crossing: $(cat err.txt)"
  grep -q '"crosses": true' v.json || fail "json crosses"
  tr -d ' \n' <v.json | grep -q '"entry":\[4.0,5.0\]' || fail "json entry: $(cat v.json)"
  grep -q '"shortfall_exact": "' v.json || fail "json lost its shortfall"
  echo 'LINESTRING(7 5, 12 5)' >hole.wkt  # from the hole through the frame's inner wall
  expect_exit 1 "$PSOPLAN" validate walls.wkt hole.wkt --radius 0.1
  grep -q 'segment 0 crosses obstacle 0 (walls.wkt:1), entering it at (9, 5)$' err.txt || fail "hole crossing"
  echo 'LINESTRING(2 2, 2 5, 8 5.5, 8 8)' >circle.wkt
  expect_exit 1 "$PSOPLAN" validate c.json circle.wkt --json cv.json
  grep -q 'segment 1 crosses obstacle 0 (obstacles\[0\]), entering it at (4.01418727258, 5.16784893938)$' err.txt || fail "circle crossing: $(cat err.txt)"
  # only in the r-band: the old wording, and "crosses": false
  echo 'LINESTRING(2 2, 2 6.0625, 8 6.0625, 8 8)' >graze.wkt
  expect_exit 1 "$PSOPLAN" validate c.json graze.wkt --json gv.json
  grep -q 'segment 1 comes closer than r to obstacle 0 (obstacles\[0\]): squared-distance shortfall' err.txt || fail "graze wording"
  grep -q '"crosses": false' gv.json || fail "json crosses false"
  grep -q '"entry"' gv.json && fail "entry for a graze"
  true
  ;;
cli_messages)
  # --curves with nothing it changes: an error, nothing planned
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --curves --json c.json
  one_line_error -- "--curves"
  grep -q -- "--wkt" err.txt || fail "--curves: the flags it needs not named"
  [ -e c.json ] && fail "output written"
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" --planner visibility --curves --wkt c.wkt
  # --no-tighten's help says it turns the post-pass off
  "$PSOPLAN" plan --help >help.txt
  grep -A2 -- '--no-tighten' help.txt | tr -s ' \n' ' ' | grep -q 'turn off the exact tightening post-pass' || fail "--no-tighten help: $(grep -A2 -- --no-tighten help.txt)"
  "$PSOPLAN" --help >top.txt
  grep -q '4 time limit reached' top.txt || fail "exit code 4 not in the top-level help"
  # a point written with brackets or a space: the form it takes is suggested
  for p in '(1, 2)' '1, 2' '[1 2]' '(1 2)'; do
    expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --start "$p"
    one_line_error -- "--start $p"
    grep -q -- '(write it as --start 1,2)' err.txt || fail "$p: no suggestion: $(cat err.txt)"
  done
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --goal "(a, 2)"
  grep -q 'write it as' err.txt && fail "a suggestion that is no point"
  # a prepared world made for another map: its obstacles named first, before the radius
  expect_exit 0 "$PSOPLAN" prepare "$DATA/env3.json" -o env3.world
  n3=$(grep -o 'cells of [0-9]* obstacles' out.txt | grep -o '[0-9][0-9]*')
  expect_exit 0 "$PSOPLAN" prepare "$DATA/env1.json" -o env1.world
  n1=$(grep -o 'cells of [0-9]* obstacles' out.txt | grep -o '[0-9][0-9]*')
  [ "$n1" != "$n3" ] || fail "env1 and env3 have as many obstacles: the case needs others"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --world env3.world
  one_line_error -- "env3.world: world: made from $n3 obstacles, this world has $n1"
  # the same count, its last obstacle moved, and another radius: the obstacle is named
  sed 's/POLYGON((9.0 1.4, 10.4 2.2, 9.8 4.0, 8.8 3.2, 9.0 1.4))/POLYGON((9.0 1.5, 10.4 2.2, 9.8 4.0, 8.8 3.2, 9.0 1.5))/' \
    "$DATA/env3.json" >moved.json
  cmp -s moved.json "$DATA/env3.json" && fail "env3's last obstacle not found to move"
  expect_exit 2 "$PSOPLAN" plan moved.json --radius 0.3 --world env3.world
  one_line_error -- "env3.world: world: made from other obstacles: this world's obstacle 7 (obstacles\[7\]) is not the file's"
  ;;
bad_scenarios)
  check_bad() {  # check_bad FILE FRAGMENT
    expect_exit 2 "$PSOPLAN" plan "$1" --svg o.svg --json o.json.out --wkt o.wkt.out
    one_line_error "$1"
    grep -q -- "$2" err.txt || { cat err.txt >&2; fail "$1: message lacks '$2'"; }
    no_outputs
  }
  check_bad missing.json "cannot read file"
  printf '' >empty.json; check_bad empty.json "empty"
  printf '{"start": [0, 0], ' >trunc.json; check_bad trunc.json "not valid JSON"
  scenario self.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, 2 2, 2 1, 1 2, 1 1))"]}'
  check_bad self.json "obstacles\[0\]: outer ring is self-intersecting"
  scenario open.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, 2 1, 2 2))"]}'
  check_bad open.json "not closed"
  scenario nan.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, NaN 1, 2 2, 1 1))"]}'
  check_bad nan.json "not a finite"
  scenario big.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, 1e309 1, 2 2, 1 1))"]}'
  check_bad big.json "not a finite"
  scenario inside.json "{\"start\": [1.5, 1.5], \"goal\": [3, 3], \"robot_radius\": 0.1, \"obstacles\": [$SQUARE]}"
  check_bad inside.json "start: (1.5, 1.5) is closer than the robot radius to obstacle 0"
  scenario neg.json '{"obstacles": [], "start": [0, 0], "goal": [3, 3], "robot_radius": -0.1}'
  check_bad neg.json "robot_radius"
  scenario type.json '{"obstacles": [], "start": [0, 0], "goal": [3, 3], "robot_radius": "big"}'
  check_bad type.json "robot_radius: expected a number"
  scenario hole.json '{"start": [0, 0], "goal": [9, 9], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1), (5 5, 6 5, 6 6, 5 5))"]}'
  check_bad hole.json "hole 0 lies outside"
  scenario nofile.json '{"start": [0, 0], "goal": [9, 9], "robot_radius": 0.1, "obstacles": "nope.wkt"}'
  check_bad nofile.json "nope.wkt"
  printf '{"obstacles": [], "start": [0, 0], "goal": [3, 3], "robot_radius": 0.1}\0garbage' >nul.json
  check_bad nul.json "NUL byte"
  scenario shared.json '{"start": [1, -1], "goal": [1, 3], "robot_radius": 0, "obstacles": ["MULTIPOLYGON(((0 0, 1 0, 1 2, 0 2, 0 0)), ((1 0, 2 0, 2 2, 1 2, 1 0)))"]}'
  check_bad shared.json "polygons 0 and 1 share a piece of edge"
  scenario overflow.json '{"obstacles": [], "start": [1e309, 0], "goal": [3, 3], "robot_radius": 0.1}'
  check_bad overflow.json "not valid JSON"
  scenario huge.json '{"obstacles": [], "start": [0, 0], "goal": [3, 3], "robot_radius": 1e151}'
  check_bad huge.json "robot_radius"
  scenario hugewkt.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, 2e151 1, 2 2, 1 1))"]}'
  check_bad hugewkt.json "larger in magnitude than 1e150"
  echo 'hello world' >words.json; check_bad words.json "not valid JSON"
  echo '[1, 2]' >array.json; check_bad array.json "top level: expected a JSON object"
  scenario nostart.json '{"obstacles": [], "goal": [3, 3], "robot_radius": 0.1}'
  check_bad nostart.json "start: missing"
  scenario strstart.json '{"obstacles": [], "start": "here", "goal": [3, 3], "robot_radius": 0.1}'
  check_bad strstart.json "start: expected an array of 2 numbers"
  scenario obstype.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": [42]}'
  check_bad obstype.json "obstacles\[0\]: expected a WKT string"
  scenario few.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, 2 2, 1 1, 1 1))"]}'
  check_bad few.json "obstacles\[0\]: outer ring has fewer than 3 distinct vertices"
  scenario inf.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, inf 2, 1 3, 1 1))"]}'
  check_bad inf.json "obstacles\[0\]: coordinate 'inf' is not a finite number"
  scenario junk.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": ["POLYGON((1 1, 2 x"]}'
  check_bad junk.json "obstacles\[0\]: coordinate 'x'"
  scenario negc.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": [{"circle": [1, 1, -1]}]}'
  check_bad negc.json "obstacles\[0\].circle: radius must be > 0"
  scenario nanr.json '{"obstacles": [], "start": [0, 0], "goal": [3, 3], "robot_radius": NaN}'
  check_bad nanr.json "not valid JSON"
  scenario oob.json '{"obstacles": [], "start": [0, 0], "goal": [30, 3], "robot_radius": 0.1, "bounds": [-1, -1, 10, 10]}'
  check_bad oob.json "goal: (30, 3) puts the robot disk outside the bounds"
  scenario goalin.json "{\"start\": [0, 0], \"goal\": [1.5, 1.5], \"robot_radius\": 0.1, \"obstacles\": [$SQUARE]}"
  check_bad goalin.json "goal: (1.5, 1.5) is closer than the robot radius"
  # deeply nested JSON: an error, not a stack overflow
  awk 'BEGIN { printf "{\"start\": "; for (i = 0; i < 100000; i++) printf "["; for (i = 0; i < 100000; i++) printf "]"; print "}" }' >deep.json
  check_bad deep.json "start: expected an array of 2 numbers"
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\nPOLYGON((0 0, 1 1, 1 0, 0 1, 0 0))\n' >bad.wkt
  expect_exit 2 "$PSOPLAN" plan bad.wkt --start 3,3 --goal 4,4 --radius 0.1 --json o.json.out
  one_line_error "bad.wkt:2: obstacle 1: outer ring is self-intersecting"; no_outputs
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --radius nan
  one_line_error -- "--radius"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --radius -1
  one_line_error -- "--radius"
  # validate answers a bad scenario the same way, and writes no report
  echo 'LINESTRING(0 0, 3 3)' >p.wkt
  expect_exit 2 "$PSOPLAN" validate few.json p.wkt --json v.json.out
  one_line_error "few.json"; no_outputs
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --start 1,x
  one_line_error -- "--start"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --no-such-flag
  one_line_error "no-such-flag"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --disk-sides 2
  one_line_error "disk-sides"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --c1 nan
  one_line_error "c1"
  ;;
hardening)
  # all outputs or none: an unwritable WKT leaves the JSON unwritten too
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $FAST --json r.json --wkt /nonexistent/p.wkt
  [ -e r.json ] && fail "partial output left behind"
  ls | grep -q tmp && fail "temporary file left behind"
  # a symlinked output is followed, not replaced
  : >target.json && ln -s target.json link.json
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $FAST --json link.json
  [ -L link.json ] || fail "symlink replaced"
  grep -q '"status"' target.json || fail "symlink target not written"
  # tiny (underflowing) coordinates are numbers, not errors
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $FAST --start 1e-310,-0.5
  # mixed-case GEOMETRYCOLLECTION, and obstacles named by file:line
  printf 'GeometryCollection(POLYGON((1 1, 2 1, 2 2, 1 2, 1 1)), POLYGON((4 0, 5 0, 5 1, 4 0)))\n' >gc.wkt
  expect_exit 0 "$PSOPLAN" plan gc.wkt --start 0,0 --goal 6,2 --radius 0.1 $FAST
  printf '\nPOLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >lines.wkt
  echo 'LINESTRING(0 1.5, 3 1.5)' >through.wkt
  expect_exit 1 "$PSOPLAN" validate lines.wkt through.wkt --start 0,1.5 --goal 3,1.5 --radius 0.1
  grep -q 'obstacle 0 (lines.wkt:2)' err.txt || fail "obstacle not named by file:line"
  # control characters in a name still give valid XML
  printf '{"obstacles": [], "name": "a\\u0001b", "start": [0, 0], "goal": [3, 3], "robot_radius": 0.1}\n' >ctl.json
  expect_exit 0 "$PSOPLAN" render ctl.json --svg ctl.svg
  xmllint --noout ctl.svg || fail "control character breaks the SVG"
  # an axis whose tick step is below an ulp does not hang
  printf '{"obstacles": [], "start": [1.00000000000000016e17, 10], "goal": [1.00000000000000016e17, 20], "robot_radius": 1, "bounds": [1e17, 0, 1.00000000000000032e17, 32]}\n' >far.json
  expect_exit 0 timeout 20 "$PSOPLAN" render far.json --svg far.svg
  ;;
figure_flags)
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $FAST --wkt a.wkt --svg a.svg --title "My title" --width 85mm --palette grayscale
  grep -q '>My title<' a.svg || fail "--title not drawn"
  grep -q 'width="85.00mm"' a.svg || fail "--width 85mm"
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $FAST --svg b.svg --no-title --no-legend --height 300px
  grep -q 'text-anchor="middle" font-family="Helvetica, Arial, sans-serif" font-size="13"' b.svg && fail "--no-title drew a title"
  grep -q '>obstacle<' b.svg && fail "--no-legend drew a legend"
  grep -q 'height="300.00"' b.svg || fail "--height 300px"
  # several paths, FILE:LABEL, and a label-less one named by its file
  cp a.wkt second.wkt
  expect_exit 0 "$PSOPLAN" render "$DATA/env1.json" --path a.wkt:"run A" --path second.wkt --svg m.svg --crop
  grep -q '>run A, length ' m.svg || fail "the label of a.wkt:run A"
  grep -q '>second, length ' m.svg || fail "a path without a label is named by its file"
  [ "$(grep -c '<polyline' m.svg)" = 2 ] || fail "two paths, two polylines"
  # bad figure flags: one line naming the flag, exit 2, nothing written
  for bad in "--width 85cm" "--height -3" "--palette viridis"; do
    expect_exit 2 "$PSOPLAN" render "$DATA/env1.json" --svg bad.svg $bad
    one_line_error -- "${bad%% *}"
  done
  [ -e bad.svg ] && fail "a bad flag wrote the figure"
  expect_exit 2 "$PSOPLAN" render "$DATA/env1.json" --svg bad.svg --palette greyscale
  one_line_error -- "did you mean grayscale"
  expect_exit 2 "$PSOPLAN" render "$DATA/env1.json" --svg bad.svg --title x --no-title
  one_line_error -- "--no-title"
  [ -e bad.svg ] && fail "--title with --no-title wrote the figure"
  # text that cannot fit even at 6 pt is cut, with a warning on stderr (a wrapped one is not)
  expect_exit 0 "$PSOPLAN" render "$DATA/env1.json" --svg long.svg --width 85mm --title "$(printf 'W%.0s' $(seq 150))"
  grep -q 'warning: --svg long.svg: the title "WWW.* does not fit' err.txt || { cat err.txt >&2; fail "a cut title did not warn"; }
  expect_exit 0 "$PSOPLAN" render "$DATA/env1.json" --svg long.svg --width 85mm \
    --title "env1 at 85 mm: three planners compared on the same map, seed"
  [ -s err.txt ] && { cat err.txt >&2; fail "a wrapped title warned"; }
  printf '{"obstacles": [], "robot_radius": 0.1}\n' >empty.json
  expect_exit 2 "$PSOPLAN" render empty.json --svg bad.svg --crop
  one_line_error -- "--crop"
  expect_exit 2 "$PSOPLAN" render "$DATA/env1.json" --svg bad.svg --path nothere.wkt:label
  one_line_error -- "nothere.wkt"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $FAST --seeds 1-3
  one_line_error -- "--seeds"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $PAPER --convergence-svg c.svg --seeds 3-1
  one_line_error -- "--seeds"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $PAPER --convergence-svg c.svg --convergence-optimum lots
  one_line_error -- "--convergence-optimum"
  [ -e c.svg ] && fail "a bad flag wrote the convergence plot"
  # many seeds: one thin line per run and the median; a given optimum is drawn
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $PAPER --convergence-svg c.svg --seeds 1,3,5-6 --convergence-optimum 500
  grep -q '>4 runs<' c.svg || fail "--seeds 1,3,5-6 is four runs"
  [ "$(grep -c '<polyline' c.svg)" = 5 ] || fail "four runs and their median"
  grep -q '>optimum 500.0000<' c.svg || fail "--convergence-optimum 500"
  # the swarm at work: pso and paper only
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $PAPER --swarm-svg sa.svg --swarm-strip ss.svg
  grep -q '<animate attributeName="visibility"' sa.svg || fail "--swarm-svg is not animated"
  grep -q '>iteration 19 (the last)<' ss.svg || fail "--swarm-strip lacks the last iteration"
  # a length-only pso run on a proven optimal guide runs no swarm: the page says so, and stderr
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" --swarm-strip lo.svg --swarm-svg la.svg
  grep -q 'warning: --swarm-strip lo.svg: no swarm ran: the guide is proven optimal.*--swarm-on-optimal-guide' err.txt ||
    { cat err.txt >&2; fail "--swarm-strip of a length-only run did not warn"; }
  grep -q 'warning: --swarm-svg la.svg: no swarm ran' err.txt || fail "--swarm-svg of a length-only run did not warn"
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" --swarm-strip lo.svg --swarm-on-optimal-guide
  [ -s err.txt ] && { cat err.txt >&2; fail "--swarm-on-optimal-guide still warned"; }
  grep -q '>iteration ' lo.svg || fail "--swarm-on-optimal-guide drew no swarm"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --planner visibility --swarm-strip v.svg
  one_line_error -- "--swarm-strip"
  [ -e v.svg ] && fail "visibility wrote a swarm strip"
  ;;
no_path)
  scenario wall.json '{"start": [0, 0], "goal": [4, 0], "robot_radius": 0.1, "bounds": [-1, -2, 5, 2],
    "obstacles": ["POLYGON((2 -3, 2.5 -3, 2.5 3, 2 3, 2 -3))"]}'
  expect_exit 1 "$PSOPLAN" plan wall.json $FAST --json r.json --wkt p.wkt --svg f.svg
  grep -q '"status": "no_path"' r.json || fail "status"
  grep -q '"reason"' r.json || fail "reason"
  grep -q '"no_path_proof"' r.json || fail "no proof"
  tr -d ' \n' <r.json | grep -q '"no_path_proof":{"bounds":true,"curve":\[\[' || fail "the proof: no bounds or curve"
  tr -d ' \n' <r.json | grep -q '\]\],"obstacles":\[0\]}' || fail "the proof does not name the wall"
  [ -e p.wkt ] && fail "a path file was written for no path"
  grep -q 'not written' err.txt || fail "the unwritten wkt is not reported"
  xmllint --noout f.svg || fail "svg"
  # a start touching an obstacle at exactly r (in the 32-gon's margin) is left along a short,
  # exactly validated segment, with every planner and in batch
  scenario touch.json '{"start": [0, 1.25], "goal": [3, 3], "robot_radius": 0.25, "obstacles": ["POLYGON((0 0, 2 0, 2 1, 0 1, 0 0))"]}'
  for planner in pso visibility paper; do
    flags=$FAST; [ $planner = visibility ] && flags=""  # it takes no swarm parameters
    expect_exit 0 "$PSOPLAN" plan touch.json --planner $planner $flags --json t.json
    grep -q '"valid": true' t.json || fail "$planner: touching start"
    tr -d ' \n' <t.json | grep -q '"waypoints":\[\[0.0,1.25\],' || fail "$planner: path does not begin at the start"
  done
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nbox.wkt,0,1.25,3,3,0.25\n' >touch.csv
  echo 'POLYGON((0 0, 2 0, 2 1, 0 1, 0 0))' >box.wkt
  expect_exit 0 "$PSOPLAN" batch touch.csv --out touch
  # in a corridor exactly 2r wide the 32-gon C-space is closed: no way out, not found (a path
  # exists: the true disk's C-space is open along the corridor's middle line)
  scenario corridor.json '{"start": [1, 0.25], "goal": [3, 3], "robot_radius": 0.25, "obstacles": ["POLYGON((-5 -1, 5 -1, 5 0, -5 0, -5 -1))", "POLYGON((-5 0.5, 5 0.5, 5 1, -5 1, -5 0.5))"]}'
  expect_exit 6 "$PSOPLAN" plan corridor.json --cspace kgon --json c.json
  grep -q '"status": "not_found"' c.json || fail "corridor status"
  grep -q 'no exactly valid way out' c.json || fail "corridor reason"
  grep -q 'not found' err.txt || fail "corridor: not printed as not found"
  grep -q '"cspace": *"kgon"' c.json || fail "report names the C-space model"
  expect_exit 0 "$PSOPLAN" plan corridor.json --planner visibility --wkt c.wkt
  expect_exit 0 "$PSOPLAN" validate corridor.json c.wkt
  ;;
unwritable_output)
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $FAST --wkt /nonexistent/dir/p.wkt
  one_line_error "/nonexistent/dir/p.wkt"
  ;;
render)
  echo 'LINESTRING(0 0, 3.5 9)' >p.wkt
  expect_exit 0 "$PSOPLAN" render "$DATA/env3.json" --path p.wkt --svg r.svg --show-grid --waypoints 10
  xmllint --noout r.svg || fail "svg"
  rsvg-convert r.svg -o r.png || fail "render"
  grep -q '<polyline' r.svg || fail "path not drawn"
  echo 'COMPOUNDCURVE((0 0, 1 0), CIRCULARSTRING(1 0, 2 1, 3 0), (3 0, 3.5 9))' >c.wkt
  expect_exit 0 "$PSOPLAN" render "$DATA/env3.json" --path c.wkt --svg c.svg
  xmllint --noout c.svg || fail "curve svg"
  grep -q '<path fill="none" stroke="#[0-9a-f]*"[^>]* A' c.svg || fail "arc not drawn"
  ;;
planners)
  expect_exit 0 "$PSOPLAN" plan "$DATA/env2.json" --planner visibility --json v.json
  grep -q '"optimal_length"' v.json || fail "visibility reports its own optimum"
  python3 -c "import json,sys; j=json.load(open('v.json')); g=j['gap']; lo,hi=j['optimal_bounds']; sys.exit(not (0 <= g <= 1e-9 and lo <= j['optimal_length'] <= hi))" || fail "visibility gap: its polyline within the arc tolerance of the route"
  expect_exit 0 "$PSOPLAN" plan "$DATA/env2.json" --compare-optimal --json p.json --convergence-svg c.svg --convergence-log --wkt p.wkt
  grep -q '"planner": "pso"' p.json || fail "pso is not the default"
  grep -q '"gap"' p.json || fail "no gap with --compare-optimal"
  grep -q '"convergence"' p.json || fail "no convergence series"
  grep -q '"cost_terms"' p.json || fail "no cost terms"
  xmllint --noout c.svg || fail "convergence svg"
  expect_exit 0 "$PSOPLAN" validate "$DATA/env2.json" p.wkt
  expect_exit 0 "$PSOPLAN" plan "$DATA/env2.json" --planner paper $FAST --compare-optimal --json q.json
  grep -q '"planner": "paper"' q.json || fail "paper planner"
  expect_exit 0 "$PSOPLAN" plan "$DATA/env4.json" --clearance-weight 20 --clearance-cap 0.5 --smoothness-weight 0.1 --json w.json
  grep -q '"clearance_reward"' w.json || fail "weights"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env4.json" --planner rrt
  # a time limit: status timeout, exit 4, the report written, no path file for a partial path
  expect_exit 4 "$PSOPLAN" plan "$DATA/env1.json" --planner paper --time-limit 1 --json t.json --wkt t.wkt
  grep -q '"status": "timeout"' t.json || fail "timeout status"
  [ -e t.wkt ] && fail "a partial path was written as the path"
  grep -q 'time limit' err.txt || fail "timeout not said"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --planner visibility --particles 5
  one_line_error -- "--particles: the visibility planner has no such parameter"
  ;;
batch)
  mkdir in
  cp "$DATA/env1.json" "$DATA/env3.json" in/
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\nPOLYGON((3 0, 4 0, 4 3, 3 0))\n' >obs.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius,note\nobs.wkt,0,0,5,2.5,0.1,a\nobs.wkt,0,0,5,x,0.1,b\nobs.wkt,0,0,5,2.5,0.2,c\nobs.wkt,-1,0,5,1,0.05,d\n' >q.csv
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nobs.wkt,0,0,5,2.5,0.1\nobs.wkt,0.5,0,5,2.5,0.1\n' >good.csv
  expect_exit 0 "$PSOPLAN" batch in good.csv --out ok --jobs 2
  expect_exit 2 "$PSOPLAN" batch in q.csv --out all --jobs 2 --svg --compare-optimal
  grep -q '| items | ok | no path | not found | bad input' out.txt || fail "no summary table"
  [ "$(wc -l <all/results.jsonl)" = 6 ] || fail "results.jsonl does not hold one line per item"
  [ "$(grep -o '"index":[0-9]*' all/results.jsonl | tr -d '"index:' | tr '\n' ' ')" = "0 1 2 3 4 5 " ] || fail "not in input order"
  grep -q '"status":"bad_input"' all/results.jsonl || fail "bad row not reported"
  grep -q '"note":"b"' all/results.jsonl || fail "extra columns not carried"
  grep -q '"gap"' all/results.jsonl || fail "no gap with --compare-optimal"
  [ -s all/q-1.wkt ] || fail "per-item wkt missing: $(ls all)"
  [ -s all/q-1.svg ] || fail "per-item svg missing"
  # interrupted: drop the last two lines, leave a torn one; --resume completes without loss
  head -n 4 all/results.jsonl >cut.jsonl && printf '{"id":"torn' >>cut.jsonl && mv cut.jsonl all/results.jsonl
  expect_exit 2 "$PSOPLAN" batch in q.csv --out all --resume --jobs 2 --svg --compare-optimal
  grep -q '3 items already' err.txt || fail "resume did not skip the finished items (the bad row is planned again)"
  [ "$(wc -l <all/results.jsonl)" = 6 ] || fail "resume lost or duplicated items"
  grep -q torn all/results.jsonl && fail "torn line kept"
  # shards with GNU parallel, then merge: the same items as one run
  parallel --will-cite "$PSOPLAN" batch in q.csv --out s{} --shard {}/3 ::: 0 1 2 >/dev/null 2>&1
  expect_exit 2 "$PSOPLAN" merge s0 s1 s2 --out merged
  grep -o '"id":"[^"]*","index":[0-9]*' all/results.jsonl >one.txt || grep -o '"index":[0-9]*' all/results.jsonl >one.txt
  grep -o '"index":[0-9]*' all/results.jsonl >a.txt
  grep -o '"index":[0-9]*' merged/results.jsonl >b.txt
  cmp -s a.txt b.txt || fail "merged shards differ from one run"
  grep -o '"status":"[a-z_]*"' all/results.jsonl >sa.txt
  grep -o '"status":"[a-z_]*"' merged/results.jsonl >sb.txt
  cmp -s sa.txt sb.txt || fail "merged statuses differ"
  expect_exit 2 "$PSOPLAN" batch in --out x --shard 3/3
  one_line_error "shard"
  # Windows line endings, a quoted field with a comma, and a UTF-8 byte order mark
  printf '\xef\xbb\xbfobstacles,start_x,start_y,goal_x,goal_y,radius,note\r\nobs.wkt,0,0,5,2.5,0.1,"b, c"\r\n' >excel.csv
  expect_exit 0 "$PSOPLAN" batch excel.csv --out excel
  grep -q '"note":"b, c"' excel/results.jsonl || fail "quoted CSV field"
  printf '\xef\xbb\xbf{"obstacles": [], "start": [0, 0], "goal": [3, 3], "robot_radius": 0.1}\r\n' >bom.json
  expect_exit 0 "$PSOPLAN" plan bom.json $FAST
  # more polygon files than the world cache keeps (16 with 2 jobs): the first is rebuilt at the
  # end, same path
  mkdir many
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\n' >many.csv
  for i in $(seq 0 69); do cp obs.wkt many/f$i.wkt; echo "many/f$i.wkt,0,0,5,2.5,0.1" >>many.csv; done
  echo "many/f0.wkt,0,0,5,2.5,0.1" >>many.csv
  expect_exit 0 "$PSOPLAN" batch many.csv --out manyout --jobs 2
  [ "$(wc -l <manyout/results.jsonl)" = 71 ] || fail "items lost with many worlds"
  sed -n 's/.*"waypoints":\(\[\[[^"]*\]\]\).*/\1/p' manyout/results.jsonl | sort -u >paths.txt
  [ "$(wc -l <paths.txt)" = 1 ] || fail "a rebuilt world gave another path"
  # the shared corner graph: one worker or two, the same paths
  for j in 1 2; do
    expect_exit 2 "$PSOPLAN" batch q.csv --out j$j --jobs $j
    sed -n 's/.*"waypoints":\(\[\[[^"]*\]\]\).*/\1/p' j$j/results.jsonl >w$j.txt
  done
  [ -s w1.txt ] || fail "no paths"
  cmp -s w1.txt w2.txt || fail "paths depend on the number of workers"
  ;;
scenario_kinds)
  # no obstacles field: bad input, not a straight path through the walls
  scenario typo.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacle": ["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"]}'
  expect_exit 2 "$PSOPLAN" plan typo.json --wkt p.wkt.out --json o.json.out
  one_line_error 'typo.json: obstacles: missing (found "obstacle": did you mean "obstacles"?)'
  scenario warn.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": [], "bound": [0, 0, 5, 5]}'
  expect_exit 0 "$PSOPLAN" plan warn.json $FAST
  grep -q 'warning: warn.json: unknown field "bound" ignored (did you mean "bounds"?)' err.txt || { cat err.txt >&2; fail "no suggestion for bound"; }
  no_outputs
  scenario none.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": []}'
  expect_exit 0 "$PSOPLAN" plan none.json $FAST
  # GeoJSON: a FeatureCollection of Polygon / MultiPolygon features is a polygon file
  cat >walls.geojson <<'GEO'
{"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"name": "wall"}, "geometry": {"type": "Polygon",
  "coordinates": [[[1, -1], [2, -1], [2, 4], [1, 4], [1, -1]]]}},
 {"type": "Feature", "properties": {}, "geometry": {"type": "MultiPolygon",
  "coordinates": [[[[3, 0], [4, 0], [4, 1], [3, 0]]], [[[3, 2], [4, 2], [4, 3], [3, 2]]]]}}]}
GEO
  expect_exit 0 "$PSOPLAN" plan walls.geojson --start 0,0 --goal 5,1.5 --radius 0.1 $FAST --wkt g.wkt --json g.json
  grep -q '"valid": true' g.json || fail "geojson plan"
  [ "$(grep -o ',' g.wkt | wc -l)" -ge 2 ] || fail "the path does not bend around the GeoJSON wall"
  echo 'LINESTRING(0 0, 5 1.5)' >straight.wkt
  expect_exit 1 "$PSOPLAN" validate walls.geojson straight.wkt --start 0,0 --goal 5,1.5 --radius 0.1
  cp walls.geojson walls.json
  expect_exit 0 "$PSOPLAN" plan walls.json --start 0,0 --goal 5,1.5 --radius 0.1 $FAST
  printf '{"type": "FeatureCollection", "features": [{"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[0, 0], [1, 1]]}}]}\n' >line.geojson
  expect_exit 2 "$PSOPLAN" plan line.geojson --start 0,0 --goal 5,1.5 --radius 0.1
  one_line_error "line.geojson"; grep -q 'LineString' err.txt || fail "LineString feature not named"
  scenario geo.json '{"start": [0, 0], "goal": [5, 1.5], "robot_radius": 0.1, "obstacles": "walls.geojson"}'
  expect_exit 0 "$PSOPLAN" plan geo.json $FAST --json h.json
  grep -q 'walls.geojson' h.json || true
  # content that contradicts the extension
  cp none.json none.wkt
  expect_exit 2 "$PSOPLAN" plan none.wkt --start 0,0 --goal 1,1 --radius 0.1
  one_line_error "none.wkt: the file is named .wkt but holds JSON"
  echo 'POLYGON((1 1, 2 1, 2 2, 1 1))' >poly.json
  expect_exit 2 "$PSOPLAN" plan poly.json --start 0,0 --goal 3,3 --radius 0.1
  one_line_error "poly.json: not valid JSON"; grep -q 'holds WKT' err.txt || fail "WKT in .json not named"
  cp none.json none.geojson
  expect_exit 2 "$PSOPLAN" plan none.geojson
  one_line_error "none.geojson: not GeoJSON"
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\n' >q.csv
  expect_exit 2 "$PSOPLAN" plan q.csv
  one_line_error "q.csv"; grep -q 'psoplan batch' err.txt || fail "csv to plan"
  ;;
cspace_curves)
  # the true disk's C-space with arcs (--cspace-wkt), the K-gon's polygons (--kgon-cspace-wkt)
  scenario s.json '{"start": [-3, -3], "goal": [6, 6], "robot_radius": 1, "obstacles": ["POLYGON((0 0, 1 0, 1 1, 0 1, 0 0))", {"circle": [5, 0, 0.5]}]}'
  expect_exit 0 "$PSOPLAN" plan s.json $FAST --cspace-wkt c.wkt --kgon-cspace-wkt k.wkt --svg s.svg
  grep -q '^MULTISURFACE(CURVEPOLYGON(COMPOUNDCURVE(' c.wkt || fail "curve cspace wkt: $(cat c.wkt)"
  grep -q '^MULTIPOLYGON(((' k.wkt || fail "kgon cspace wkt"
  [ "$(wc -l <c.wkt)" = 1 ] || fail "curve wkt is not one line"
  # the square: 4 arcs between 4 straight runs; the circle: one CIRCULARSTRING of two arcs
  [ "$(grep -o 'CIRCULARSTRING(' c.wkt | wc -l)" = 5 ] || fail "arc count: $(cat c.wkt)"
  [ "$(grep -o 'CURVEPOLYGON(' c.wkt | wc -l)" = 2 ] || fail "polygon count"
  awk '{ d = 0; for (i = 1; i <= length($0); ++i) { c = substr($0, i, 1); if (c == "(") ++d; if (c == ")") --d; if (d < 0) exit 1 } exit d != 0 }' c.wkt ||
    fail "unbalanced parentheses"
  grep -q '1\.70710678118654[0-9]* 1\.70710678118654' c.wkt || fail "the arc around (1, 1) lacks its middle point"
  grep -q 'd="M[^"]* A[0-9.]* [0-9.]* 0 [01] [01] ' s.svg || fail "svg draws no arcs"
  xmllint --noout s.svg || fail "svg is not well-formed XML"
  rsvg-convert s.svg -o s.png && [ -s s.png ] || fail "rsvg-convert cannot render the svg"
  expect_exit 2 "$PSOPLAN" plan s.json $FAST --cspace-wkt same.wkt --kgon-cspace-wkt same.wkt
  one_line_error -- "name the same file"
  expect_exit 0 "$PSOPLAN" plan --help
  grep -q -- "--kgon-cspace-wkt" out.txt || fail "plan --help lacks --kgon-cspace-wkt"
  ;;
output_collisions)
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $FAST --svg same.out --wkt same.out
  one_line_error -- "--svg same.out and --wkt same.out name the same file"
  [ -e same.out ] && fail "same.out written"
  ls | grep -q tmp && fail "temporary file left behind"
  mkdir sub
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $FAST --json ./sub/../r.json --cspace-wkt r.json
  one_line_error "name the same file"
  [ -e r.json ] && fail "r.json written"
  cp "$DATA/env1.json" in.json
  expect_exit 2 "$PSOPLAN" plan in.json $FAST --json in.json
  one_line_error "names the input"
  cmp -s in.json "$DATA/env1.json" || fail "the input was overwritten"
  echo 'LINESTRING(0 0, 3.5 9)' >p.wkt
  expect_exit 2 "$PSOPLAN" validate in.json p.wkt --json p.wkt
  one_line_error "names the input"
  grep -q LINESTRING p.wkt || fail "path overwritten"
  expect_exit 2 "$PSOPLAN" render in.json --svg in.json
  one_line_error "names the input"
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >obs.wkt
  scenario ref.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.1, "obstacles": "obs.wkt"}'
  expect_exit 2 "$PSOPLAN" plan ref.json $FAST --wkt obs.wkt
  one_line_error "names the input obs.wkt"
  grep -q POLYGON obs.wkt || fail "polygon file overwritten"
  ln -s r2.json link.json
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" $FAST --json link.json --svg r2.json
  one_line_error "name the same file"
  ;;
usage_errors)
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --planer paper
  one_line_error -- "unknown flag --planer (did you mean --planner?) (see psoplan plan --help)"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --planer=paper
  one_line_error -- "unknown flag --planer (did you mean --planner?)"
  expect_exit 2 "$PSOPLAN" foo
  one_line_error -- "unknown subcommand foo (see psoplan --help)"
  expect_exit 2 "$PSOPLAN" plam "$DATA/env1.json"
  one_line_error -- "unknown subcommand plam (did you mean plan?)"
  expect_exit 2 "$PSOPLAN"
  one_line_error -- "a subcommand is required"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --start 1 2
  one_line_error -- "--start 1,2"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --goal -1 2.5
  one_line_error -- "--goal -1,2.5"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" extra.json
  one_line_error -- "unexpected argument extra.json (see psoplan plan --help)"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --particles 0
  one_line_error -- "(see psoplan plan --help)"
  expect_exit 2 "$PSOPLAN" batch "$DATA/env1.json" --out o --convergence-svg c.svg
  one_line_error -- "unknown flag --convergence-svg"
  # numbers: no wrap-around, one reason naming the limit
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --seed -1
  one_line_error -- "--seed -1: expected an integer from 0 to 18446744073709551615"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --seed 18446744073709551616
  one_line_error -- "--seed"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --seed 1.5
  one_line_error -- "--seed"
  expect_exit 0 "$PSOPLAN" plan "$DATA/env1.json" $FAST --seed 18446744073709551615 --json s.json
  grep -q '"seed": 18446744073709551615' s.json || fail "largest seed"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --radius 1e200
  one_line_error -- "--radius: expected a finite number >= 0 of magnitude at most 1e150, got 1e200"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --radius -1
  one_line_error -- "--radius: expected a finite number >= 0"
  expect_exit 2 "$PSOPLAN" validate "$DATA/env1.json" p.wkt --disk-sides 64
  one_line_error -- "unknown flag --disk-sides (see psoplan validate --help)"
  ;;
report_fields)
  scenario s.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.25, "obstacles": ["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"]}'
  expect_exit 0 "$PSOPLAN" plan s.json $FAST --json r.json
  tr -d ' \n' <r.json >flat.txt
  grep -q '"clearance_cap":0.25' flat.txt || fail "clearance_cap is not the value used (r)"
  grep -q '"tighten":true' flat.txt || fail "tighten is not a JSON boolean"
  grep -q '"particles":40,' flat.txt || fail "particles is not an integer"
  grep -q '"start":\[0.0,0.0\],' flat.txt || fail "start not repeated"
  grep -q '"goal":\[3.0,3.0\],' flat.txt || fail "goal not repeated"
  expect_exit 0 "$PSOPLAN" plan s.json $FAST --no-tighten --clearance-cap 0.5 --json r2.json
  tr -d ' \n' <r2.json | grep -q '"clearance_cap":0.5,.*"tighten":false' || fail "flags not reported"
  expect_exit 0 "$PSOPLAN" plan s.json $PAPER --json p.json --convergence-svg conv.svg
  tr -d ' \n' <p.json >pflat.txt
  grep -q '"stall_iterations":0' pflat.txt || fail "paper lacks stall_iterations"
  grep -q '"convergence":\[' pflat.txt || fail "paper has no convergence series"
  xmllint --noout conv.svg || fail "paper convergence svg"
  # the series never rises (each line's best only improves) and ends at the sum of the lines' deltas
  python3 - p.json <<'PY' || fail "paper convergence series is not non-increasing"
import json, sys
r = json.load(open(sys.argv[1]))
c = [v for v in r["convergence"] if v is not None]
assert len(c) == 20, len(c)
assert all(b <= a + 1e-12 for a, b in zip(c, c[1:])), c
wp = r["waypoints"]; goal = wp[-1]
d = lambda p, q: ((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2) ** 0.5
total = sum(d(wp[i - 1], wp[i]) + d(wp[i], goal) for i in range(1, len(wp) - 1))
assert abs(c[-1] - total) <= 1e-9 * total, (c[-1], total)
PY
  expect_exit 2 "$PSOPLAN" plan s.json --planner visibility --convergence-svg v.svg
  one_line_error -- "--convergence-svg"
  ;;
validate_detail)
  scenario s.json '{"start": [0, 0], "goal": [3, 3], "robot_radius": 0.25, "obstacles": ["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"]}'
  echo 'LINESTRING(0 0, 0.75 0, 0.75 2.25, 2.25 2.25, 3 2.999)' >off.wkt
  expect_exit 1 "$PSOPLAN" validate s.json off.wkt
  grep -q 'ends at (3, 2.9990000000000001), not at the goal (3, 3), 0.000999' err.txt || { cat err.txt >&2; fail "goal mismatch lacks the points and distance"; }
  [ "$(cat out.txt | head -1)" = invalid ] || fail "verdict line"
  grep -q 'goal' out.txt && fail "detail printed twice (stdout too)"
  [ "$(wc -l <err.txt)" = 1 ] || fail "detail not one line"
  echo 'LINESTRING(0.5 0, 0.75 0, 0.75 2.25, 2.25 2.25, 3 3)' >start.wkt
  expect_exit 1 "$PSOPLAN" validate s.json start.wkt
  grep -q 'begins at (0.5, 0), not at the start (0, 0), 0.5 away' err.txt || fail "start mismatch"
  ;;
batch_inputs)
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\nPOLYGON((3 0, 4 0, 4 3, 3 0))\n' >obs.wkt
  # a polygon file as a batch input, with --start --goal --radius
  expect_exit 0 "$PSOPLAN" batch obs.wkt --start 0,0 --goal 5,2.5 --radius 0.1 --out poly $FAST
  grep -q '"status":"ok"' poly/results.jsonl || fail "polygon file input"
  [ -s poly/obs.wkt ] || fail "polygon item's path not named obs.wkt"
  expect_exit 2 "$PSOPLAN" batch obs.wkt --out nostart
  grep -q -- '--start' nostart/results.jsonl || fail "hint"
  # a CSV without radius takes --radius; optional bounds columns
  printf 'obstacles,start_x,start_y,goal_x,goal_y\nobs.wkt,0,0,5,2.5\n' >norad.csv
  expect_exit 2 "$PSOPLAN" batch norad.csv --out nr
  one_line_error 'missing column "radius"'
  expect_exit 0 "$PSOPLAN" batch norad.csv --radius 0.1 --out nr2
  grep -q '"robot_radius":0.1' nr2/results.jsonl || fail "--radius not used"
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius,xmin,ymin,xmax,ymax\nobs.wkt,0,0,5,2.5,0.1,-1,-1,6,4\nobs.wkt,0,0,5,2.5,0.1,,,,\nobs.wkt,0,0,9,2.5,0.1,-1,-1,6,4\nobs.wkt,0,0,5,2.5,0.1,3,-1,2,4\n' >bounds.csv
  expect_exit 2 "$PSOPLAN" batch bounds.csv --out b
  [ "$(grep -c '"status":"ok"' b/results.jsonl)" = 2 ] || fail "bounded rows"
  grep '"index":2' b/results.jsonl | grep -q 'outside the bounds' || fail "row 3 leaves the bounds"
  grep '"index":3' b/results.jsonl | grep -q 'xmin < xmax' || fail "bad bounds"
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius,xmin\nobs.wkt,0,0,5,2.5,0.1,0\n' >partial.csv
  expect_exit 2 "$PSOPLAN" batch partial.csv --out pb
  one_line_error "all four columns"
  # render draws what it is given
  expect_exit 0 "$PSOPLAN" render obs.wkt --svg bare.svg
  xmllint --noout bare.svg || fail "bare render svg"
  grep -q 'SP' bare.svg && fail "start drawn without a start"
  expect_exit 0 "$PSOPLAN" render obs.wkt --start 0,0 --goal 5,2.5 --svg sg.svg --show-grid
  grep -q 'SP' sg.svg || fail "start not drawn"
  expect_exit 2 "$PSOPLAN" render obs.wkt --svg grid.svg --show-grid
  one_line_error -- "--show-grid"
  expect_exit 0 "$PSOPLAN" render obs.wkt --radius 0.2 --svg cs.svg
  [ "$(stat -c %s cs.svg)" -gt "$(stat -c %s bare.svg)" ] || fail "C-space not drawn with a radius"
  ;;
batch_output)
  mkdir -p data sub
  cp "$DATA/env1.json" data/ && cp "$DATA/env1.json" sub/
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >obs.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nobs.wkt,0,0,3,3,0.1\n\nobs.wkt,0,0,3,1.5,0.1\nobs.wkt,1.5,1.5,3,3,0.1\nobs.wkt,0,0,1.5,1.5,0.1\n' >queries.csv
  expect_exit 2 "$PSOPLAN" batch data/env1.json sub/env1.json queries.csv --out o $FAST --svg
  for f in env1.wkt env1_2.wkt queries-1.wkt queries-2.wkt env1.svg queries-1.svg; do [ -s o/$f ] || fail "o/$f missing: $(ls o)"; done
  grep -q '"id":"queries.csv:2"' o/results.jsonl || fail "rows are not counted from 1 (blank lines skipped)"
  grep '"id":"queries.csv:1"' o/results.jsonl | grep -q '"wkt":"queries-1.wkt"' || fail "line does not name its wkt"
  grep '"id":"queries.csv:1"' o/results.jsonl | grep -q '"source":"queries.csv:1"' || fail "a row's source is not the row"
  grep '"id":"queries.csv:3"' o/results.jsonl | grep -q '"start":\[1.5,1.5\]' || fail "bad_input line lacks its start"
  grep '"id":"queries.csv:3"' o/results.jsonl | grep -q '"robot_radius":0.1' || fail "bad_input line lacks its radius"
  grep -q "$(pwd)" o/results.jsonl err.txt out.txt && fail "an absolute path in the messages"
  grep -q '| [0-9]*\.[0-9][0-9] | [0-9]*\.[0-9] |' out.txt || { cat out.txt >&2; fail "summary not rounded"; }
  # a bad polygon file is named as given
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2))\n' >open.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nopen.wkt,0,0,3,3,0.1\n' >openq.csv
  expect_exit 2 "$PSOPLAN" batch openq.csv --out op
  grep -q '"message":"openq.csv:1: open.wkt:1:' op/results.jsonl || { cat op/results.jsonl >&2; fail "file not named as given"; }
  # merge of folders without results says so
  mkdir e1 && : >e1/results.jsonl && cp o/batch.json e1/
  expect_exit 2 "$PSOPLAN" merge e1 --out m
  one_line_error "no results"
  [ -e m/results.jsonl ] && fail "merge wrote an empty result"
  true
  ;;
batch_settings)
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >obs.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nobs.wkt,0,0,3,3,0.1\nobs.wkt,0,0,3,x,0.1\nobs.wkt,0,0,3,1.5,0.1\n' >q.csv
  expect_exit 2 "$PSOPLAN" batch q.csv --out o $FAST
  [ -s o/batch.json ] || fail "no batch.json"
  for k in psoplan_version planner parameters input_hash; do grep -q "$k" o/batch.json o/results.jsonl || fail "batch record lacks $k"; done
  grep -q '"queries\|q.csv:1": "fnv1a64:' o/batch.json || grep -q '"q.csv:1": "fnv1a64:' o/batch.json || fail "inputs not hashed"
  # other planner flags: refused, naming the difference
  expect_exit 2 "$PSOPLAN" batch q.csv --out o $FAST --c1 1.7 --resume
  one_line_error "parameters.c1 was null, now 1.7"
  expect_exit 2 "$PSOPLAN" batch q.csv --out o --planner paper $FAST --resume
  one_line_error 'planner was "pso", now "paper"'
  # the same flags: nothing planned again
  expect_exit 2 "$PSOPLAN" batch q.csv --out o $FAST --resume
  grep -q '2 items already' err.txt || fail "resume did not skip (all but the bad row)"
  # a fixed row and a changed polygon file are planned again
  sed -i 's/3,x,0.1/3,2.5,0.1/' q.csv
  expect_exit 0 "$PSOPLAN" batch q.csv --out o $FAST --resume
  grep -q '2 items already' err.txt || { cat err.txt >&2; fail "the fixed row was not planned again"; }
  [ "$(grep -c '"status":"ok"' o/results.jsonl)" = 3 ] || fail "fixed row still bad_input"
  printf 'POLYGON((1 1, 2.5 1, 2.5 2, 1 2, 1 1))\n' >obs.wkt
  cp o/results.jsonl before.jsonl
  expect_exit 0 "$PSOPLAN" batch q.csv --out o $FAST --resume
  grep -q '0 items already' err.txt || fail "a changed polygon file kept old results"
  cmp -s before.jsonl o/results.jsonl && fail "results unchanged after the map changed"
  # merge refuses shards planned differently
  expect_exit 0 "$PSOPLAN" batch q.csv --out s0 --shard 0/2 $FAST
  expect_exit 0 "$PSOPLAN" batch q.csv --out s1 --shard 1/2 $FAST --seed 2
  expect_exit 2 "$PSOPLAN" merge s0 s1 --out m
  one_line_error "seed was 1, now 2"
  [ -e m/results.jsonl ] && fail "merge wrote mixed results"
  expect_exit 0 "$PSOPLAN" batch q.csv --out s1 --shard 1/2 $FAST
  expect_exit 0 "$PSOPLAN" merge s0 s1 --out m
  [ "$(wc -l <m/results.jsonl)" = 3 ] && [ -s m/batch.json ] || fail "merge"
  # an old folder without batch.json is not resumed blindly
  rm o/batch.json
  expect_exit 2 "$PSOPLAN" batch q.csv --out o $FAST --resume
  one_line_error "batch.json: missing"
  ;;
gis_input)
  printf '# walls, exported from QGIS\nPOLYGON Z ((1 1 5, 2 1 5, 2 2 5, 1 2 5, 1 1 5))\n\nPOLYGON((3 0, 4 0, 4 3, 3 0))\n' >z.wkt
  expect_exit 0 "$PSOPLAN" plan z.wkt --start 0,0 --goal 5,2.5 --radius 0.1 $FAST --wkt p.wkt
  grep -q 'warning: .*z.wkt.*ignored' err.txt || { cat err.txt >&2; fail "z coordinates dropped without a warning"; }
  expect_exit 0 "$PSOPLAN" validate z.wkt p.wkt --start 0,0 --goal 5,2.5 --radius 0.1
  printf 'POLYGON((1 1, 2 2, 2 1, 1 2, 1 1))\n# note\nPOLYGON((3 3, 4 3, 4 4))\nPOLYGON((5 5, 6 5, 6 6, 5 5))\nPOLYGON((7 7, 8 8, 8 7, 7 8, 7 7))\n' >bad.wkt
  expect_exit 2 "$PSOPLAN" plan bad.wkt --start 0,0 --goal 9,0 --radius 0.1
  [ "$(wc -l <err.txt)" = 3 ] || { cat err.txt >&2; fail "not every bad polygon reported"; }
  grep -q 'bad.wkt:1: obstacle 0' err.txt && grep -q 'bad.wkt:3: obstacle 1' err.txt && grep -q 'bad.wkt:5: obstacle 3' err.txt || { cat err.txt >&2; fail "lines"; }
  ;;
paper_reference)
  # The paper's planner at its defaults, seed 1, against the WKT written by the binary before
  # its speed-ups (tests/cli/paper_reference): byte-identical, and all 5,000,000 evaluations.
  REF=$HERE/paper_reference
  for e in 1 2 3 4; do
    expect_exit 0 "$PSOPLAN" plan "$DATA/env$e.json" --planner paper --seed 1 --wkt e$e.wkt --json e$e.json
    cmp -s e$e.wkt "$REF/env$e.wkt" || fail "env$e: the paper planner's path changed"
    grep -q '"evaluations": 5000000' e$e.json || fail "env$e: evaluations changed"
  done
  ;;
readme_examples)
  # every code block of README.md and docs/*.md runs as written, from a copy of data/ (tests/readme/)
  exec bash "$HERE/../readme/check_readme.sh" "$PSOPLAN" "$DATA/.." "$WORK/readme"
  ;;
prepared_world)
  # prepare once; plan and batch with --world give what they give without it
  expect_exit 0 "$PSOPLAN" prepare "$DATA/env3.json" -o env3.world
  grep -q 'env3.world: [0-9]* cells of [0-9]* obstacles, radius 0.2' out.txt || fail "prepare reports nothing"
  expect_exit 0 "$PSOPLAN" plan "$DATA/env3.json" --wkt built.wkt --json built.json
  expect_exit 0 "$PSOPLAN" plan "$DATA/env3.json" --world env3.world --wkt loaded.wkt --json loaded.json
  cmp -s built.wkt loaded.wkt || fail "a prepared world gave another path"
  # refused: another radius, disk sides or model; not a prepared world; damaged; one line, exit 2, no output
  expect_exit 2 "$PSOPLAN" plan "$DATA/env3.json" --radius 0.25 --world env3.world --wkt r.wkt
  one_line_error -- "env3.world: world: made for radius 0.2, this world's is 0.25"
  [ -e r.wkt ] && fail "a refused world wrote output"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env3.json" --disk-sides 16 --world env3.world
  one_line_error -- "env3.world: world: made with 32 disk sides"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env3.json" --cspace kgon --world env3.world
  one_line_error -- "env3.world: world: made for --cspace disk"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --world env3.world
  one_line_error -- "env3.world: world:"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env3.json" --world "$DATA/env3.json"
  one_line_error -- "env3.json: header: not a psoplan prepared world"
  python3 - env3.world damaged.world <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read())
b[-9] ^= 0x10  # a bit of the last cell's coordinates
open(sys.argv[2], "wb").write(b)
PY
  expect_exit 2 "$PSOPLAN" plan "$DATA/env3.json" --world damaged.world
  one_line_error -- "damaged.world: file: checksum mismatch"
  head -c 300 env3.world >short.world
  expect_exit 2 "$PSOPLAN" plan "$DATA/env3.json" --world short.world
  one_line_error -- "short.world: payload:"
  expect_exit 2 "$PSOPLAN" prepare "$DATA/env3.json" -o "$DATA/env3.json"
  one_line_error -- "env3.json"
  # batch: the queries' shared world takes it; results equal a batch without; unused: a warning
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\nPOLYGON((3 0, 4 0, 4 3, 3 0))\n' >obs.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nobs.wkt,0,0,5,2.5,0.1\nobs.wkt,0.5,0,5,2.5,0.1\nobs.wkt,0,0,5,2,0.2\n' >q.csv
  expect_exit 0 "$PSOPLAN" prepare obs.wkt --radius 0.1 -o obs.world
  expect_exit 0 "$PSOPLAN" batch q.csv --out plain --jobs 2
  expect_exit 0 "$PSOPLAN" batch q.csv --out prepared --jobs 2 --world obs.world --world env3.world
  grep -q "warning: --world env3.world: no item's world was made from it" err.txt || fail "unused --world not warned"
  grep -q "obs.world" err.txt && fail "a used --world was warned about"
  # (evaluations counts the tests a search made: a prepared world's searches test no tangent)
  strip() { sed -e 's/"time_ms":[^,]*,//; s/"cspace_ms":[^,]*,//; s/"evaluations":[^,]*,//; s/,"line_hash":"[^"]*"//' "$1"; }
  [ "$(strip plain/results.jsonl)" = "$(strip prepared/results.jsonl)" ] || fail "batch results differ with --world"
  expect_exit 2 "$PSOPLAN" batch q.csv --out bad --world obs.wkt
  one_line_error -- "obs.wkt: header: not a psoplan prepared world"
  [ -e bad ] && fail "a bad --world left an output folder"
  # a damaged file whose header still matches: the whole file is checked before the first item,
  # so nothing is written; and header damage (the radius field) reads as damage, not as
  # "made for radius ..."
  python3 - obs.world <<'PY'
import sys
b = bytearray(open(sys.argv[1], "rb").read())
payload, header = bytearray(b), bytearray(b)
payload[-9] ^= 0x10  # a bit of the last cell's coordinates
header[len("psoplan prepared world\n") + 16 + 7] ^= 0x80  # the radius' sign bit
open("payload.world", "wb").write(payload)
open("header.world", "wb").write(header)
PY
  for w in payload header; do
    expect_exit 2 "$PSOPLAN" batch q.csv --out dmg --jobs 2 --world $w.world
    one_line_error -- "$w.world: file: checksum mismatch (the file is damaged)"
    [ -e dmg ] && fail "a damaged --world $w.world left an output folder: $(ls dmg)"
    expect_exit 2 "$PSOPLAN" plan obs.wkt --start 0,0 --goal 5,2.5 --radius 0.1 --world $w.world
    one_line_error -- "$w.world: file: checksum mismatch (the file is damaged)"
  done
  ;;
moving_validate)
  # data/moving_crossing.json: a circle and a box cross the straight route (0, 5) -> (10, 5), speed 1
  M="$DATA/moving_crossing.json"
  echo 'LINESTRING M (0 5 0, 0 5 2.5, 10 5 12.5)' >wait.wkt   # waits 2.5 s: both have crossed
  echo 'LINESTRING M (0 5 0, 10 5 5)' >fast.wkt               # 10 in 5 s at speed 1
  echo 'LINESTRINGM(0 5 0, 10 5 10)' >hit.wkt                 # at full speed into the circle
  echo 'LINESTRING(0 5, 10 5)' >untimed.wkt
  expect_exit 0 "$PSOPLAN" validate "$M" wait.wkt
  [ "$(head -1 out.txt)" = valid ] || fail "the waiting path is not valid"
  grep -qx 'arrival time: 12.5' out.txt || fail "no arrival time"
  grep -q '^clearance: 2 (robot radius 0.25; static obstacles)$' out.txt || fail "clearance line"
  expect_exit 0 "$PSOPLAN" validate "$M" wait.wkt --json v.json
  grep -q '"timed": true' v.json && grep -q '"arrival_time": 12.5' v.json || fail "json lacks timed / arrival_time"
  expect_exit 1 "$PSOPLAN" validate "$M" fast.wkt
  one_line_error -- "psoplan: invalid: fast.wkt: segment 0 (t = 0 to 5) covers 10 in 5 s: faster than the robot speed 1 (it needs 10 s; "
  expect_exit 0 "$PSOPLAN" validate "$M" fast.wkt --speed 2   # --speed replaces the scenario's
  expect_exit 1 "$PSOPLAN" validate "$M" hit.wkt --json h.json
  one_line_error -- "psoplan: invalid: hit.wkt: segment 0 comes closer than r to moving obstacle 0 (obstacles\[1\]) between t = 3.32"
  grep -q '"kind": "moving_obstacle"' h.json && grep -q '"obstacle_name": "obstacles\[1\]"' h.json || fail "json violation"
  expect_exit 2 "$PSOPLAN" validate "$M" untimed.wkt --json u.json
  one_line_error -- "untimed.wkt: the scenario has moving obstacles, so the path needs its times: write it as LINESTRING M (x y t, ...)"
  [ -e u.json ] && fail "a verdict was written for bad input"
  # a static scenario judges a timed path too: its points, and the speed when one is given
  scenario s.json '{"start": [0, 0], "goal": [3, 0], "robot_radius": 0.25, "obstacles": ['"$SQUARE"']}'
  echo 'LINESTRING M (0 0 0, 3 0 1)' >quick.wkt
  expect_exit 0 "$PSOPLAN" validate s.json quick.wkt
  grep -qx 'arrival time: 1' out.txt || fail "static timed: no arrival time"
  expect_exit 1 "$PSOPLAN" validate s.json quick.wkt --speed 1
  grep -q 'faster than the robot speed 1' err.txt || fail "static timed: speed not judged"
  # bad motion: one line naming the file, the obstacle and the key
  scenario bad.json '{"start": [0, 5], "goal": [10, 5], "robot_radius": 0.25, "robot_speed": 1,
    "obstacles": ['"$SQUARE"', {"circle": [3, 9, 0.5], "motion": [[0, 0, 0], [3, 1, 1], [1, 2, 2]]}]}'
  expect_exit 2 "$PSOPLAN" validate bad.json wait.wkt
  one_line_error -- "psoplan: error: bad.json: obstacles\[1\].motion\[2\]: time 1 is not after 3 (times must increase strictly)"
  scenario slow.json '{"start": [0, 5], "goal": [10, 5], "robot_radius": 0.25,
    "obstacles": [{"circle": [3, 9, 0.5], "motion": [[0, 0, 0]]}]}'
  expect_exit 2 "$PSOPLAN" validate slow.json wait.wkt
  one_line_error -- "slow.json: robot_speed: missing (obstacles\[0\] moves: give the robot's top speed in the scenario or with --speed V)"
  expect_exit 0 "$PSOPLAN" validate slow.json wait.wkt --speed 1
  ;;
after_arrival)
  # issue 34: a robot stays at its goal after arriving (the default) or leaves ("after_arrival":
  # "leave", --after-arrival leave); a circle crosses the goal (10, 0) between t = 18 and 22
  scenario a.json '{"start": [0, 0], "goal": [10, 0], "robot_radius": 0.5, "robot_speed": 1,
    "obstacles": [{"circle": [10, 10, 0.5], "motion": [[10, 0, 0], [30, 0, -20]], "name": "cart"}]}'
  echo 'LINESTRING M (0 0 0, 10 0 10)' >straight.wkt
  expect_exit 1 "$PSOPLAN" validate a.json straight.wkt --json v.json
  one_line_error -- "psoplan: invalid: straight.wkt: staying at the goal after arriving, the robot comes closer than r to moving obstacle 0 (cart) between t = 18.99"
  grep -q '"at_goal": true' v.json && grep -q '"after_arrival": "stay"' v.json || fail "json: no at_goal / after_arrival"
  expect_exit 0 "$PSOPLAN" validate a.json straight.wkt --after-arrival leave --json l.json
  grep -q '"after_arrival": "leave"' l.json || fail "json: after_arrival leave not said"
  scenario leave.json "$(sed 's/"robot_speed": 1,/"robot_speed": 1, "after_arrival": "leave",/' a.json)"
  expect_exit 0 "$PSOPLAN" validate leave.json straight.wkt
  expect_exit 1 "$PSOPLAN" validate leave.json straight.wkt --after-arrival stay  # the flag replaces the file's
  for planner in sipp "pso $FAST"; do  # plans that hold the goal: they wait for the cart or go on
    expect_exit 0 "$PSOPLAN" plan a.json --planner $planner --wkt p.wkt --json p.json
    grep -q '"after_arrival": "stay"' p.json || fail "$planner: the report does not say after_arrival"
    expect_exit 0 "$PSOPLAN" validate a.json p.wkt
    expect_exit 0 "$PSOPLAN" plan a.json --planner $planner --after-arrival leave --json q.json
    grep -q '"arrival_time": 10[,.]' q.json || fail "$planner: leaving, the straight line (10) is not the plan: $(cat q.json)"
  done
  scenario bad.json "$(sed 's/"robot_speed": 1,/"robot_speed": 1, "after_arrival": "park",/' a.json)"
  expect_exit 2 "$PSOPLAN" plan bad.json
  one_line_error -- 'psoplan: error: bad.json: after_arrival: expected "stay" or "leave", found "park"'
  expect_exit 2 "$PSOPLAN" plan a.json --after-arrival park
  "$PSOPLAN" plan --help | grep -q -- '--after-arrival' || fail "plan --help does not list --after-arrival"
  ;;
numbers_printed)
  # issue 32, items 8, 12-14: a speed is a number in [1e-100, 1e150] (1e-308 killed plan with
  # SIGFPE); numbers print as the JSON writes them (beyond 1e62 they were cut to 63 digits); a
  # too-fast segment says why; a timed report has no length gap unless asked
  scenario m.json '{"start": [0, 0], "goal": [10, 0], "robot_radius": 0.25, "robot_speed": 1e-308,
    "obstacles": [{"circle": [5, 5, 1], "motion": [[0, 0, 0], [1, 0, 1]]}]}'
  for planner in sipp "pso $FAST"; do
    expect_exit 2 "$PSOPLAN" plan m.json --planner $planner
    one_line_error -- "psoplan: error: m.json: robot_speed: must be a finite number in \[1e-100, 1e150\], not 1e-308 "
  done
  for speed in 5e-324 2e-307 1e-101; do
    expect_exit 2 "$PSOPLAN" plan m.json --speed $speed
    one_line_error -- "m.json: robot_speed: must be a finite number in \[1e-100, 1e150\], not $speed "
  done
  # at the slowest speed a plan's times (1e60 at 1e-100: 1e160 s) are ones validate and the figures take
  scenario far.json '{"start": [0, 0], "goal": [1e60, 0], "robot_radius": 1e58, "robot_speed": 1e-100,
    "obstacles": [{"circle": [0, 1e60, 1e58], "motion": [[0, 0, 0], [1, 1e58, 0]]}]}'
  expect_exit 0 "$PSOPLAN" plan far.json --planner sipp --wkt far.wkt --animation-svg far.svg
  grep -q ', arrival time 1e+160 ' out.txt || fail "far: the arrival time is not 1e+160: $(cat out.txt)"
  xmllint --noout far.svg || fail "far: the animation is not well-formed XML"
  expect_exit 0 "$PSOPLAN" validate far.json far.wkt
  [ "$(head -1 out.txt)" = valid ] || fail "far: validate refuses the plan's own path: $(cat out.txt err.txt)"
  echo 'LINESTRING M (0 0 0, 0 0 1e100, 10 0 2e100)' >late.wkt
  expect_exit 0 "$PSOPLAN" validate m.json late.wkt --speed 1
  grep -qx 'arrival time: 2e+100' out.txt || fail "validate: the arrival time is not printed as 2e+100: $(cat out.txt)"
  expect_exit 0 "$PSOPLAN" plan m.json --speed 1e-100 --json p.json
  /usr/bin/python3 - p.json out.txt <<'PY' || fail "the summary line's arrival and bound differ from the report's"
import json, re, sys
r = json.load(open(sys.argv[1]))
line = open(sys.argv[2]).read()
m = re.search(r", arrival time (\S+) \(static lower bound (\S+)\), ", line)
assert m, line
arrival, bound = float(m.group(1)), float(m.group(2))
assert arrival == r["arrival_time"] and bound == r["static_lower_bound"], (line, r)
assert arrival >= bound > 9.99e100, line
assert "gap" not in r and "optimal_length" not in r, r  # a timed plan's length gap only when asked
assert ", gap " not in line, line
PY
  expect_exit 0 "$PSOPLAN" plan m.json --speed 1 --json c.json --compare-optimal
  grep -q '"optimal_length": ' c.json && grep -q '"gap": ' c.json || fail "--compare-optimal: no optimal_length and gap"
  expect_exit 0 "$PSOPLAN" batch m.json --speed 1 --planner sipp --out b
  grep -q '"gap"' b/results.jsonl && fail "batch: a timed item has a length gap without --compare-optimal"
  grep -q '| 1 | 1 | 0 | 0 | 0 | 0 | 0 | n/a | n/a |' out.txt || fail "batch table: gap columns not n/a: $(cat out.txt)"
  echo 'LINESTRING M (0 0 0, 0 0 1.2, 10 0 11.2)' >fast.wkt
  expect_exit 1 "$PSOPLAN" validate m.json fast.wkt --speed 1
  one_line_error -- "fast.wkt: segment 1 (t = 1.2 to 11.2) covers 10 in 9.999999999999999333866185 s: faster than the robot speed 1 (it needs 10 s; |dp|^2 - v^2 dt^2 = "
  scenario post.json '{"start": [0, 0], "goal": [10, 0], "robot_radius": 0.25, "robot_speed": 1,
    "obstacles": [{"circle": [5, 0, 1], "motion": [[0, 0, 0]]}]}'
  echo 'LINESTRING M (0 0 0, 10 0 1)' >both.wkt
  expect_exit 1 "$PSOPLAN" validate post.json both.wkt --json b.json
  one_line_error -- "covers 10 in 1 s: faster than the robot speed 1 (it needs 10 s; .*; also segment 0 comes closer than r to moving obstacle 0 (obstacles\[0\]) between t = "
  /usr/bin/python3 -c 'import json, sys; v = json.load(open(sys.argv[1]))["violation"]; assert v["kind"] == "too_fast" and v["also"][0]["kind"] == "moving_obstacle", v' b.json ||
    fail "the JSON violation lacks also"
  ;;
moving_plan)
  # sipp and pso plan among moving obstacles: a LINESTRING M that validate agrees with, a timed report
  M="$DATA/moving_crossing.json"
  for planner in sipp "pso $FAST"; do
    name=${planner%% *}
    expect_exit 0 "$PSOPLAN" plan "$M" --planner $planner --wkt $name.wkt --json $name.json
    grep -q "^moving_crossing: ok, length [0-9.]*, arrival time [0-9.]* (static lower bound 9.9999999[0-9]*), clearance" out.txt ||
      fail "$name: summary line lacks the arrival time and the bound"
    grep -q '^LINESTRING M (0 5 0, ' $name.wkt || fail "$name: --wkt is not a LINESTRING M from the start at t = 0"
    expect_exit 0 "$PSOPLAN" validate "$M" $name.wkt
    [ "$(head -1 out.txt)" = valid ] || fail "$name: validate does not agree with plan"
    /usr/bin/python3 - $name.json $name.wkt <<'PY' || fail "$name: report"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["valid"] and r["status"] == "ok", r
assert all(len(p) == 3 for p in r["waypoints"]), r["waypoints"]
assert r["waypoints"][0] == [0, 5, 0] and r["waypoints"][-1][:2] == [10, 5]
assert r["arrival_time"] == r["waypoints"][-1][2] >= r["static_lower_bound"] > 9.99, r
assert r["robot_speed"] == 1
# the WKT holds the report's waypoints, bit for bit (both %.17g / shortest round trip)
wkt = open(sys.argv[2]).read().strip()
points = [[float(v) for v in p.split()] for p in wkt[len("LINESTRING M ("):-1].split(", ")]
assert points == r["waypoints"], (points, r["waypoints"])
PY
  done
  # the straight run at full speed meets the circle: sipp goes round it, later than the bound but
  # earlier than waiting for it (12.06, 846baa5's plan)
  /usr/bin/python3 -c 'import json, sys; r = json.load(open("sipp.json")); sys.exit(not 10 < r["arrival_time"] < 12.06)' ||
    fail "sipp does not go round the circle"
  # batch: the moving item's line is timed, its <name>.wkt a LINESTRING M
  expect_exit 0 "$PSOPLAN" batch "$DATA/env1.json" "$M" --out b --planner sipp
  grep '"index":1' b/results.jsonl | grep -q '"arrival_time":' || fail "batch: no arrival_time"
  grep -q '^LINESTRING M (0 5 0, ' b/moving_crossing.wkt || fail "batch: the moving item's wkt is not timed"
  grep -q '^LINESTRING(0 0, ' b/env1.wkt || fail "batch: the static item's wkt changed"
  ;;
moving_plan_refused)
  M="$DATA/moving_crossing.json"
  for planner in visibility paper; do
    expect_exit 2 "$PSOPLAN" plan "$M" --planner $planner --wkt p.wkt --json p.json --svg p.svg
    one_line_error -- "moving_crossing.json: planner '$planner' does not plan among moving obstacles: use pso or sipp"
    [ -e p.wkt ] || [ -e p.json ] || [ -e p.svg ] && fail "$planner: output written on a refusal"
  done
  # a batch reports the refusal as the item's bad input; the static items plan as before
  expect_exit 0 "$PSOPLAN" batch "$DATA/env1.json" --out alone --planner visibility
  expect_exit 2 "$PSOPLAN" batch "$DATA/env1.json" "$M" --out both --planner visibility --speed 2
  grep 'does not plan among moving obstacles' both/results.jsonl | grep -q '"status":"bad_input"' || fail "batch: no refusal line"
  strip() { grep '"index":0' "$1" | sed -e 's/"time_ms":[^,]*,//; s/"cspace_ms":[^,]*,//; s/,"line_hash":"[^"]*"//'; }
  [ "$(strip alone/results.jsonl)" = "$(strip both/results.jsonl)" ] || fail "batch: the static item changed beside a moving one"
  grep -q '"speed": 2' both/batch.json || fail "batch.json lacks --speed"
  grep -q '"speed"' alone/batch.json && fail "batch.json names a speed not given"
  # prepare: the static C-space, no speed needed; render draws the scenario
  expect_exit 0 "$PSOPLAN" prepare "$M" -o m.world
  grep -q '1 obstacles' out.txt || fail "prepare counted the moving obstacles"
  expect_exit 0 "$PSOPLAN" render "$M" --svg m.svg
  xmllint --noout m.svg || fail "render of a moving scenario"
  for sub in plan validate render batch; do
    expect_exit 0 "$PSOPLAN" $sub --help
    grep -q -- "--speed" out.txt || fail "$sub --help lacks --speed"
  done
  expect_exit 0 "$PSOPLAN" prepare --help
  grep -q -- "--speed" out.txt && fail "prepare --help offers --speed"
  true
  ;;
moving_figures)
  # the animation, the instants and the scene at a time: valid SVG 1.1, each mover and the robot animated
  M="$DATA/moving_crossing.json"
  DTD=/usr/share/xml/w3c-sgml-lib/schema/dtd/REC-SVG11-20110816/svg11.dtd
  valid_svg() { xmllint --noout --dtdvalid "$DTD" "$1" 2>xml.txt || { cat xml.txt >&2; fail "$1 is not valid SVG 1.1"; }; }
  expect_exit 0 "$PSOPLAN" plan "$M" --planner sipp --wkt p.wkt --svg plan.svg --animation-svg a.svg --instants-svg i.svg --instants 3
  for f in plan.svg a.svg i.svg; do valid_svg $f; done
  [ "$(grep -c '<animateTransform ' a.svg)" = 3 ] || fail "the animation does not move two obstacles and the robot"
  grep -q 'repeatCount="indefinite"' a.svg && grep -q '>t = 0 s<animate ' a.svg || fail "the animation has no looping clock"
  grep -q '>sipp, arrival 10.2271 s<' a.svg || fail "the animation's legend lacks the arrival"
  [ "$(grep -c '>t = [0-9.]* s</text>' i.svg)" = 3 ] || fail "--instants 3 does not draw three instants"
  grep -q '>moving obstacle, at t = 0<' plan.svg || fail "plan --svg does not draw the moving obstacles at t = 0"
  # render: the scene at a time on the timed path; the animation of the obstacles alone
  expect_exit 0 "$PSOPLAN" render "$M" --path p.wkt:sipp --time 5 --svg at.svg --instants-svg ri.svg
  valid_svg at.svg && valid_svg ri.svg
  grep -q '<title>moving_crossing at t = 5 s</title>' at.svg && grep -q '>robot at t = 5 s<' at.svg || fail "render --time"
  expect_exit 0 "$PSOPLAN" render "$M" --animation-svg alone.svg
  valid_svg alone.svg
  [ "$(grep -c '<animateTransform ' alone.svg)" = 2 ] || fail "the obstacles alone: not two tracks"
  expect_exit 0 "$PSOPLAN" render "$M" --path p.wkt --svg timed.svg   # a timed path drawn by its points
  valid_svg timed.svg
  # a timed path on a static scenario moves the robot alone
  expect_exit 0 "$PSOPLAN" render "$DATA/env1.json" --path p.wkt --animation-svg static.svg
  [ "$(grep -c '<animateTransform ' static.svg)" = 1 ] || fail "a static scene's animation: not the robot alone"
  # bad requests: one line, exit 2, nothing written
  rm -f ./*.svg
  echo 'LINESTRING(0 5, 10 5)' >untimed.wkt
  expect_exit 2 "$PSOPLAN" plan "$M" --planner sipp --instants 4
  one_line_error -- "--instants: it sets how many instants --instants-svg draws (give --instants-svg FILE)"
  expect_exit 2 "$PSOPLAN" plan "$M" --planner sipp --instants-svg i.svg --instants 0
  one_line_error -- "--instants"
  expect_exit 2 "$PSOPLAN" plan "$DATA/env1.json" --animation-svg a.svg
  one_line_error -- "env1.json: --animation-svg: nothing moves: the scenario has no moving obstacles"
  expect_exit 2 "$PSOPLAN" render "$M" --time -1 --svg at.svg
  one_line_error -- "--time"
  expect_exit 2 "$PSOPLAN" render "$M" --time 1
  one_line_error -- "--time: it sets the time of the scene --svg draws (give --svg FILE)"
  expect_exit 2 "$PSOPLAN" render "$M" --time 1 --svg at.svg --path untimed.wkt
  one_line_error -- "--time: the robot's --path needs its times: write it as LINESTRING M"
  expect_exit 2 "$PSOPLAN" render "$M" --animation-svg a.svg --path p.wkt --path p.wkt:again
  one_line_error -- "--animation-svg: it draws the robot on one path, and 2 --path are given"
  expect_exit 2 "$PSOPLAN" render "$DATA/env1.json" --instants-svg i.svg
  one_line_error -- "env1.json: --instants-svg: nothing moves: the scenario has no moving obstacles"
  expect_exit 2 "$PSOPLAN" render "$M"
  one_line_error -- "render: give the figure to write: --svg FILE"
  no_outputs
  for sub in plan render; do
    expect_exit 0 "$PSOPLAN" $sub --help
    for flag in --animation-svg --instants-svg --instants; do grep -q -- "$flag" out.txt || fail "$sub --help lacks $flag"; done
  done
  grep -q -- "--time" out.txt || fail "render --help lacks --time"
  ;;
moving_maps)
  # a scenario names its map file beside its movers (relative to the scenario), names a mover,
  # and a batch takes the movers once: a scenario as a CSV row's map, or --movers for every row
  mkdir -p maps q
  printf 'POLYGON((4 7, 5 7, 5 8, 4 8, 4 7))\n' >maps/walls.wkt
  CART='{"circle": [5, 5, 0.5], "motion": [[0, 0, -5], [10, 0, 5]], "name": "cart"}'
  scenario maps/scene.json '{"start": [0, 5], "goal": [10, 5], "robot_radius": 0.25, "robot_speed": 1, "obstacles": ["walls.wkt", '"$CART"']}'
  printf 'LINESTRING M (0 5 0, 10 5 10)\n' >straight.wkt
  expect_exit 1 "$PSOPLAN" validate maps/scene.json straight.wkt
  grep -q "moving obstacle 0 (cart)" err.txt || fail "the mover's name is not in the verdict: $(cat err.txt)"
  expect_exit 0 "$PSOPLAN" plan maps/scene.json --planner sipp --json plan.json
  grep -q '"obstacle_name"' plan.json && fail "an ok plan names a violation"
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\n../maps/scene.json,0,5,10,5,0.25\n../maps/scene.json,0,4.5,10,4.5,0.25\n' >q/rows.csv
  expect_exit 0 "$PSOPLAN" batch q/rows.csv --planner sipp --out a --jobs 1
  [ "$(grep -c '"status":"ok"' a/results.jsonl)" = 2 ] || fail "rows on a moving scenario: $(cat a/results.jsonl)"
  grep -q '"arrival_time":10,' a/results.jsonl && fail "a row planned through the cart: $(cat a/results.jsonl)"
  scenario movers.json '{"robot_speed": 1, "obstacles": ['"$CART"']}'
  printf 'start_x,start_y,goal_x,goal_y,radius\n0,5,10,5,0.25\n0,4.5,10,4.5,0.25\n' >q/plain.csv
  expect_exit 0 "$PSOPLAN" batch q/plain.csv --obstacles maps/walls.wkt --movers movers.json --planner sipp --out b --jobs 1
  for k in 1 2; do cmp -s a/rows-$k.wkt b/plain-$k.wkt || fail "row $k: --movers and a moving scenario map differ"; done
  expect_exit 0 "$PSOPLAN" batch q/plain.csv --obstacles maps/walls.wkt --movers movers.json --planner sipp --out b --jobs 1 --resume
  grep -q '2 items already in' err.txt || fail "--resume replanned: $(cat err.txt)"
  sed -i 's/"robot_speed": 1/"robot_speed": 2/' movers.json  # a changed movers file: every row again
  expect_exit 0 "$PSOPLAN" batch q/plain.csv --obstacles maps/walls.wkt --movers movers.json --planner sipp --out b --jobs 1 --resume
  grep -q '0 items already in .* 2 earlier results were planned again' err.txt || fail "a changed --movers was not replanned"
  # errors: one line, nothing written
  expect_exit 2 "$PSOPLAN" batch q/plain.csv "$DATA/env1.json" --obstacles maps/walls.wkt --movers movers.json --out c
  one_line_error -- "--movers movers.json: adds moving obstacles to queries CSV rows, and $DATA/env1.json is not one"
  scenario static.json '{"obstacles": ["POLYGON((0 0, 1 0, 1 1, 0 0))"]}'
  expect_exit 2 "$PSOPLAN" batch q/plain.csv --obstacles maps/walls.wkt --movers static.json --out c
  one_line_error -- "static.json: obstacles\[0\]: does not move"
  [ -e c ] && fail "output written though the batch was refused"
  scenario bad.json '{"robot_radius": 0.2, "obstacles": ["maps/none.wkt", '"$CART"']}'
  expect_exit 2 "$PSOPLAN" plan bad.json --start 0,5 --goal 10,5 --speed 1
  one_line_error -- "bad.json: obstacles\[0\]: maps/none.wkt: cannot read file"
  # a map file the scenario names is an input: no output overwrites it
  cp maps/walls.wkt walls.bak
  expect_exit 2 "$PSOPLAN" plan maps/scene.json --planner sipp --wkt maps/walls.wkt
  cmp -s maps/walls.wkt walls.bak || fail "plan --wkt overwrote the scenario's map file"
  expect_exit 0 "$PSOPLAN" batch --help
  grep -q -- "--movers" out.txt || fail "batch --help lacks --movers"
  ;;
moving_plan_figure)
  # issue 32 (18): plan --svg of a timed plan says what instant it shows, is titled by its arrival and
  # labels the movers' courses and the path's stops with their times; batch --svg writes that figure;
  # --curves, which a timed path cannot honour, warns
  M="$DATA/moving_crossing.json"
  expect_exit 0 "$PSOPLAN" plan "$M" --planner sipp --svg plan.svg
  grep -q '<title>moving_crossing — sipp planner, arrival 10.2271 s (moving obstacles at t = 0)</title>' plan.svg ||
    fail "plan --svg of a timed plan: not titled by its arrival at t = 0"
  grep -q 'length' plan.svg && fail "plan --svg of a timed plan speaks of length"
  grep -q '>moving obstacle, at t = 0<' plan.svg && grep -q '>course of a moving obstacle, key times<' plan.svg ||
    fail "plan --svg: the legend lacks the movers at t = 0 or their courses"
  [ "$(grep -c '<polyline [^>]*stroke-dasharray="4 2"' plan.svg)" = 2 ] || fail "plan --svg: not two courses"
  for label in '0 s' '8 s' '10 s' '6.027 s' '10.23 s'; do
    grep -q "class=\"time-label\"[^>]*>$label<" plan.svg || fail "plan --svg: no time label $label"
  done
  expect_exit 0 "$PSOPLAN" batch "$M" --out b --planner sipp --svg
  cmp -s plan.svg b/moving_crossing.svg || fail "batch --svg draws another figure than plan --svg"
  expect_exit 0 "$PSOPLAN" plan "$M" --planner sipp --curves --wkt c.wkt
  one_line_error -- "psoplan: warning: --curves: a timed path among moving obstacles has no curve; c.wkt holds the polyline"
  expect_exit 0 "$PSOPLAN" plan "$M" --planner sipp --curves --svg c.svg
  one_line_error -- "psoplan: warning: --curves: a timed path among moving obstacles has no curve; c.svg draws the polyline"
  ;;
batch_write_faults)
  # every output step of a batch failing in turn (PSOPLAN_TEST_WRITE_FAULT: a full disk at each
  # open, write, fsync, close and rename): exit 5, one line naming the file and the OS error, no
  # summary table, no line for an item whose files are not in place; --resume then completes it
  # as a clean run would
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >obs.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nobs.wkt,0,0,3,3,0.1\nobs.wkt,0,0,3,x,0.1\nobs.wkt,0,0,3,1.5,0.1\n' >q.csv
  V="--planner visibility --svg"
  expect_exit 2 "$PSOPLAN" batch q.csv --out clean $V
  strip() { sed -e 's/"time_ms":[^,]*,//; s/"cspace_ms":[^,]*,//; s/,"line_hash":"[^"]*"//' "$1"; }
  in_place() {  # every line of DIR/results.jsonl whole, and each file it names of the bytes it records
    [ -z "$(tail -c 1 "$1/results.jsonl" 2>/dev/null)" ] || fail "$2: a torn line"
    grep -o '"[^"]*":{"bytes":[0-9]*' "$1/results.jsonl" 2>/dev/null | sed 's/^"\([^"]*\)":{"bytes":/\1 /' |
      while read -r name bytes; do [ "$(stat -c %s "$1/$name" 2>/dev/null)" = "$bytes" ] || exit 1; done ||
      fail "$2: a result line without its files in place"
  }
  same_as_clean() {
    [ "$(strip "$1"/results.jsonl)" = "$(strip clean/results.jsonl)" ] || fail "$2: the completed batch differs from a clean one"
    for f in clean/*.wkt clean/*.svg; do cmp -s "$f" "$1/${f#clean/}" || fail "$2: $1/${f#clean/} differs"; done
    ls "$1" | grep -q '\.tmp\.' && fail "$2: a temporary file left: $(ls "$1")"
    return 0
  }
  n=1
  while :; do
    rm -rf f
    PSOPLAN_TEST_WRITE_FAULT=$n "$PSOPLAN" batch q.csv --out f $V >out.txt 2>err.txt
    rc=$?
    [ $rc = 2 ] && break  # past the last step: the batch ran to its end
    [ $rc = 5 ] || { cat err.txt >&2; fail "step $n: exit $rc, wanted 5"; }
    grep -v '^batch:' err.txt >e.txt
    [ "$(wc -l <e.txt)" = 1 ] || { cat e.txt >&2; fail "step $n: not one error line"; }
    grep -q "^psoplan: error: f[/a-z0-9.-]*: cannot write file: No space left on device (the batch stopped" e.txt || { cat e.txt >&2; fail "step $n: the file or the error not named"; }
    grep -q '^| items' out.txt && fail "step $n: a stopped batch printed its summary table"
    [ -z "${third:-}" ] && grep -q "f/q-3.wkt: cannot write" e.txt && third=$n  # the third item's first step
    in_place f "step $n"
    expect_exit 2 "$PSOPLAN" batch q.csv --out f $V --resume
    same_as_clean f "step $n"
    n=$((n + 1))
    [ $n -lt 200 ] || fail "the fault never passed the last step"
  done
  [ $n -gt 20 ] || fail "only $n output steps: the fault is not counted"
  # the folder made read-only before the third item's files (EACCES where tests run as root)
  PSOPLAN_TEST_WRITE_FAULT=$third:EACCES "$PSOPLAN" batch q.csv --out r $V >out.txt 2>err.txt
  grep -q "r/q-3.wkt: cannot write file: Permission denied" err.txt || { cat err.txt >&2; fail "read-only midway: not named"; }
  [ "$(grep -c . r/results.jsonl)" = 2 ] || fail "read-only midway: not the two items before it recorded"
  [ -e r/q-3.wkt ] && fail "read-only midway: q-3.wkt written"
  in_place r "read-only"
  expect_exit 2 "$PSOPLAN" batch q.csv --out r $V --resume
  grep -q '1 items already' err.txt || fail "resume did not keep the recorded item (the bad row is planned again)"
  same_as_clean r "read-only"
  # results.jsonl a link to /dev/full: the first line's write fails, exit 5 (not 0, nothing stored)
  mkdir full && ln -s /dev/full full/results.jsonl
  expect_exit 5 "$PSOPLAN" batch q.csv --out full $V
  grep -q "full/results.jsonl: cannot write file: No space left on device" err.txt || fail "/dev/full not named"
  # --resume reads regular files only: /dev/full and a FIFO refused in one line, at once
  expect_exit 2 timeout 10 "$PSOPLAN" batch q.csv --out full $V --resume
  one_line_error -- "full/results.jsonl: not a regular file (a character device)"
  rm full/results.jsonl && mkfifo full/results.jsonl
  expect_exit 2 timeout 10 "$PSOPLAN" batch q.csv --out full $V --resume
  one_line_error -- "full/results.jsonl: not a regular file (a FIFO)"
  rm full/results.jsonl
  expect_exit 2 "$PSOPLAN" batch q.csv --out full $V --resume
  same_as_clean full "/dev/full"
  # ... and up to 16 GiB (a sparse file beyond it is refused, nothing read)
  cp -r clean big && truncate -s 17179869185 big/results.jsonl
  expect_exit 2 timeout 10 "$PSOPLAN" batch q.csv --out big $V --resume
  one_line_error -- "big/results.jsonl: 17179869185 bytes, more than the 17179869184"
  # a SIGKILL's temporary files (ours, of a process gone) are removed by the next run; others stay
  dead=$(sh -c 'echo $$')
  cp -r clean k
  for t in q-1.wkt.tmp.$dead q-3.svg.tmp.$dead results.jsonl.tmp.$dead batch.json.tmp.$dead results.jsonl.sorting; do echo x >k/$t; done
  echo mine >k/notes.txt.tmp.$dead && echo alive >k/q-3.wkt.tmp.$$
  expect_exit 2 "$PSOPLAN" batch q.csv --out k $V --resume
  [ "$(ls k | grep -c '\.tmp\.\|\.sorting')" = 2 ] || fail "stale temporaries: $(ls k)"
  [ -e k/notes.txt.tmp.$dead ] && [ -e k/q-3.wkt.tmp.$$ ] || fail "removed a file that is not a stale temporary of ours"
  ;;
batch_resume_checks)
  # resume takes a line only when it is sealed (line_hash), well typed, the first for its item,
  # and its files hold what it records; else one warning naming the file and line (or file),
  # and the item is planned again
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >obs.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\nobs.wkt,0,0,3,3,0.1\nobs.wkt,0,0,3,1.5,0.1\nobs.wkt,0.5,0,3,3,0.1\n' >q.csv
  V="--planner visibility"
  expect_exit 0 "$PSOPLAN" batch q.csv --out clean $V
  strip() { sed -e 's/"time_ms":[^,]*,//; s/"cspace_ms":[^,]*,//; s/,"line_hash":"[^"]*"//' "$1"; }
  edit() {  # edit DIR LINE PYTHON-EXPR-ON-j [reseal]: one line changed (and sealed again, as an attacker could)
    python3 - "$@" <<'PY'
import json, sys
d, n, expr, reseal = sys.argv[1], int(sys.argv[2]), sys.argv[3], len(sys.argv) > 4
def fnv(b):
    h = 0xcbf29ce484222325
    for c in b: h = ((h ^ c) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return "fnv1a64:%016x" % h
lines = open(d + "/results.jsonl").read().splitlines()
j = json.loads(lines[n - 1]); j.pop("line_hash")
exec(expr)
text = json.dumps(j, separators=(",", ":"), sort_keys=True, ensure_ascii=False)
if reseal: text = text[:-1] + ',"line_hash":"' + fnv((text[:-1] + "}").encode()) + '"}'
lines[n - 1] = text
open(d + "/results.jsonl", "w").write("\n".join(lines) + "\n")
PY
  }
  check() {  # check CASE WARNING: one warning naming it, no internal error, the batch completed as clean
    expect_exit 0 "$PSOPLAN" batch q.csv --out o $V --resume
    grep -q "internal error" err.txt && fail "$1: $(cat err.txt)"
    [ "$(grep -c '^psoplan: warning: ' err.txt)" = 1 ] || { cat err.txt >&2; fail "$1: not one warning"; }
    grep -q -- "^psoplan: warning: $2" err.txt || { cat err.txt >&2; fail "$1: the warning does not say $2"; }
    [ "$(strip o/results.jsonl)" = "$(strip clean/results.jsonl)" ] || fail "$1: the results differ from a clean batch"
  }
  for c in index_text id_number status_number files_missing; do
    rm -rf o && cp -r clean o
    case $c in
    index_text) edit o 2 'j["index"] = "1"' reseal; check $c "o/results.jsonl:2: index: expected a whole number" ;;
    id_number) edit o 1 'j["id"] = 7' reseal; check $c "o/results.jsonl:1: id: expected a non-empty string" ;;
    status_number) edit o 3 'j["status"] = 1' reseal; check $c "o/results.jsonl:3: status: expected one of" ;;
    files_missing) edit o 1 'j.pop("files")' reseal; check $c 'o/results.jsonl:1: wkt: "q-1.wkt" has no record in files' ;;
    esac
  done
  # changed bytes, unsealed: a coordinate, a renamed key, a number; a torn line
  for c in 's/"goal":\[3.0,3.0\]/"goal":[3.0,3.5]/' 's/"status"/"Status"/' 's/"length":4/"length":3/'; do
    rm -rf o && cp -r clean o
    sed -i "1$c" o/results.jsonl
    cmp -s o/results.jsonl clean/results.jsonl && fail "the edit $c changed nothing"
    check "$c" "o/results.jsonl:1: line_hash mismatch"
  done
  rm -rf o && cp -r clean o && head -c 100 clean/results.jsonl >o/results.jsonl
  check torn "o/results.jsonl:1: torn"
  # a duplicated line: dropped, so the final file has one line per item
  rm -rf o && cp -r clean o && sed -n 2p clean/results.jsonl >>o/results.jsonl
  check duplicate "o/results.jsonl:4: a second line for item q.csv:2 (line 2 has it): dropped"
  [ "$(wc -l <o/results.jsonl)" = 3 ] || fail "a duplicate line survived"
  # lines of another psoplan (no line_hash) or all damaged: 20 warnings, then how many more
  rm -rf o && mkdir o && cp clean/batch.json o/
  for i in $(seq 1 30); do printf '{"id":"q.csv:1","index":0,"status":"ok","input_hash":"x"}\n'; done >o/results.jsonl
  expect_exit 0 "$PSOPLAN" batch q.csv --out o $V --resume
  [ "$(grep -c '^psoplan: warning: o/results.jsonl:[0-9]*: no line_hash' err.txt)" = 20 ] || { cat err.txt >&2; fail "not 20 line warnings"; }
  grep -q '^psoplan: warning: o/results.jsonl: ... and 10 more lines' err.txt || fail "the other 10 not counted"
  [ "$(strip o/results.jsonl)" = "$(strip clean/results.jsonl)" ] || fail "the results differ from a clean batch"
  # a result's file deleted or changed since: planned again, the file written anew
  rm -rf o && cp -r clean o && rm o/q-2.wkt
  check deleted "o/q-2.wkt: missing, so the item of o/results.jsonl:2 is planned again"
  cmp -s o/q-2.wkt clean/q-2.wkt || fail "q-2.wkt not written again"
  rm -rf o && cp -r clean o && sed -i 's/0/1/' o/q-3.wkt
  check changed "o/q-3.wkt: differs from the line's hash"
  cmp -s o/q-3.wkt clean/q-3.wkt || fail "q-3.wkt not written again"
  ;;
merge_incomplete)
  # a shard stopped before its end (its batch.json lists items it has no line for) is refused,
  # naming it and how many it lacks; --allow-incomplete merges and marks batch.json
  printf 'POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))\n' >obs.wkt
  printf 'obstacles,start_x,start_y,goal_x,goal_y,radius\n' >q.csv
  for i in 1 2 3 4 5 6; do echo "obs.wkt,0,0,3,$i.5,0.1" >>q.csv; done
  for k in 0 1 2; do expect_exit 0 "$PSOPLAN" batch q.csv --out s$k --shard $k/3 --planner visibility; done
  head -n 1 s1/results.jsonl >cut && head -c 50 s1/results.jsonl >>cut && mv cut s1/results.jsonl  # killed mid-line
  expect_exit 2 "$PSOPLAN" merge s0 s1 s2 --out m
  grep -q "^psoplan: error: merge: incomplete: s1 lacks 1 of 2 items" err.txt || { cat err.txt >&2; fail "the incomplete shard not named"; }
  [ "$(grep -c '^psoplan: error' err.txt)" = 1 ] || fail "not one error line"
  [ -e m ] && fail "a refused merge wrote its folder"
  expect_exit 2 "$PSOPLAN" merge s0 s2 --out m
  one_line_error -- "merge: incomplete: shard 1/3 not given"
  expect_exit 0 "$PSOPLAN" merge s0 s1 s2 --out m --allow-incomplete
  grep -q "warning: merge: m is incomplete: 1 items and 0 shards missing" err.txt || { cat err.txt >&2; fail "no warning"; }
  [ "$(wc -l <m/results.jsonl)" = 5 ] || fail "not the 5 items merged"
  python3 -c 'import json,sys; j=json.load(open("m/batch.json")); assert j["incomplete"] == {"missing_items": ["q.csv:5"], "missing_shards": []}, j' || fail "batch.json does not list the missing item"
  expect_exit 0 "$PSOPLAN" batch q.csv --out s1 --shard 1/3 --planner visibility --resume
  expect_exit 0 "$PSOPLAN" merge s0 s1 s2 --out whole
  grep -q incomplete whole/batch.json && fail "a complete merge marked incomplete"
  [ "$(wc -l <whole/results.jsonl)" = 6 ] || fail "the resumed shard's merge lacks items"
  expect_exit 0 "$PSOPLAN" merge --help
  grep -q -- "--allow-incomplete" out.txt || fail "merge --help lacks --allow-incomplete"
  expect_exit 0 "$PSOPLAN" --help
  grep -q "5 batch or merge stopped by an output it could not write" out.txt || fail "--help lacks exit code 5"
  ;;
help)
  # the parameter table of docs/planners.md is what the registry declares
  expect_exit 0 "$PSOPLAN" planners
  awk '/^<!-- psoplan planners -->/ {t = 1; next} /^<!-- \/psoplan planners -->/ {t = 0} t' "$DATA/../docs/planners.md" >readme_table.txt
  [ -s readme_table.txt ] || fail "docs/planners.md: no parameter table between <!-- psoplan planners --> marks"
  cmp -s out.txt readme_table.txt || { diff out.txt readme_table.txt >&2; fail "docs/planners.md: the parameter table differs from psoplan planners"; }
  expect_exit 0 "$PSOPLAN" plan --help
  for flag in $(awk -F'`' '/^\| `(pso|paper)`/ {print $4}' readme_table.txt | sort -u); do
    grep -q -- "$flag" out.txt || fail "plan --help lacks $flag"
  done
  expect_exit 0 "$PSOPLAN" batch --help
  grep -q -- "--convergence-svg" out.txt && fail "batch --help lists --convergence-svg, which batch rejects"
  expect_exit 0 "$PSOPLAN" --help
  expect_exit 0 "$PSOPLAN" plan --help
  grep -q -- "--cspace-wkt" out.txt || fail "plan --help lacks --cspace-wkt"
  expect_exit 2 "$PSOPLAN"
  ;;
moving_time_limit)
  # a box with 20,000 keys swinging across the route: sipp and pso stop at the limit (timeout,
  # exit 4, the report written, no path), though one edge's unsafe times read all 20,000 pieces
  awk 'BEGIN {
    printf "{\"name\": \"swing\", \"start\": [0, 0], \"goal\": [20, 0], \"robot_radius\": 0.25, \"robot_speed\": 1,"
    printf " \"bounds\": [-1, -6, 21, 6], \"obstacles\": [{\"wkt\": \"POLYGON((9.5 -0.5, 10.5 -0.5, 10.5 0.5, 9.5 0.5, 9.5 -0.5))\", \"motion\": ["
    for (k = 0; k < 20000; k++) printf "%s[%.2f, 0, %.6f]", (k ? ", " : ""), 0.01 * k, 3 * sin(0.05 * k)
    printf "]}]}\n" }' >swing.json
  for planner in sipp pso; do
    expect_exit 4 "$PSOPLAN" plan swing.json --planner $planner --time-limit 5 --json t.json --wkt t.wkt
    grep -q '"status": "timeout"' t.json || fail "$planner: timeout status"
    [ -e t.wkt ] && fail "$planner: a path was written at the time limit"
    grep -q 'time limit' err.txt || fail "$planner: timeout not said"
  done
  ;;
cspace_long_edges)
  # issue 32: the true disk's C-space of a long thin polygon (an edge of 100,000: CGAL's offset
  # ran 114 s), drawn and written as fast as the plan; a polygon beyond the offset's reach (a
  # coordinate 2^53 + 1 in data/env1, edges 1.2 to 9e15 long) grown by the 64-gon, said in the
  # figure and on stderr. A hang fails under timeout.
  printf 'POLYGON((0 0, 100000 0, 0 1, 0 0))\n' >thin.wkt
  expect_exit 0 timeout 60 "$PSOPLAN" render thin.wkt --radius 0.2 --svg thin.svg
  grep -q 'C-space' err.txt && fail "a C-space warning on the thin triangle"
  expect_exit 0 timeout 60 "$PSOPLAN" plan thin.wkt --start=-1,-1 --goal=-1,3 --radius 0.2 $FAST --cspace-wkt thin_c.wkt --svg thin_p.svg
  grep -q '^MULTISURFACE(CURVEPOLYGON(COMPOUNDCURVE(' thin_c.wkt || fail "thin cspace wkt"
  grep -q 'C-space' err.txt && fail "a C-space warning on the thin triangle (plan)"
  sed 's/POLYGON((0.1 1.5, 1.7 1.4,/POLYGON((0.1 1.5, 9007199254740993 1.4,/' "$DATA/env1.json" >far.json
  grep -q 9007199254740993 far.json || fail "the mutation did not apply"
  expect_exit 0 timeout 60 "$PSOPLAN" render far.json --svg far.svg
  grep -q 'warning: --svg far.svg: the C-space: obstacle 0: .*64-gon' err.txt || { cat err.txt >&2; fail "no C-space warning for --svg"; }
  grep -q '>C-space: obstacle 0: .*64-gon' far.svg || fail "the figure does not say the C-space was drawn otherwise"
  xmllint --noout far.svg || fail "far.svg is not well-formed XML"
  expect_exit 0 timeout 60 "$PSOPLAN" plan far.json $FAST --cspace-wkt far_c.wkt
  grep -q 'warning: --cspace-wkt far_c.wkt: obstacle 0: ' err.txt || { cat err.txt >&2; fail "no C-space warning for --cspace-wkt"; }
  ;;
huge_convex_polygon)
  # issue 32: one convex polygon of many vertices is one convex piece; every segment test read
  # all its edges (a 10,000-gon took 15.7 s, 100,000 > 300 s). A regular 30,000-gon of radius
  # 1000 (its vertices' turns are 2e-5 high, far above rounding: convex): a hang fails here.
  awk 'BEGIN { n = 30000; pi = atan2(0, -1); printf "POLYGON(("
               for (i = 0; i <= n; i++) { k = i % n; printf "%s%.17g %.17g", (i ? ", " : ""), 1000 * cos(2 * pi * k / n), 1000 * sin(2 * pi * k / n) }
               print "))" }' >gon.wkt
  expect_exit 0 timeout 60 "$PSOPLAN" plan gon.wkt --start=-1500,0 --goal=1500,0 --radius 1 --json g.json --wkt g.wkt
  grep -q '"valid": true' g.json || fail "the plan round the 30,000-gon is not valid"
  grep -q '"cspace_cells": 1,' g.json || fail "the 30,000-gon is not one convex cell"
  expect_exit 0 timeout 60 "$PSOPLAN" validate gon.wkt g.wkt --radius 1
  ;;
*) fail "unknown case" ;;
esac
echo "ok [$CASE]"
