#!/usr/bin/env bash
# Every code block of README.md runs as written (issue 22, item 6), from a folder laid out as
# the repository root: a copy of data/ (nothing else: a block may use only what data/ ships)
# and psoplan on PATH.
#   sh      each line runs with bash, in order, and must exit 0
#   json    a scenario: `psoplan plan` on it must exit 0
#   wkt     a path: `psoplan validate data/env1.json` on it gives a verdict (exit 0 or 1), not bad input
#   python  run by python/tests/test_readme.py; cpp and cmake: built against the installed
#           package and run by tests/package/check_package.sh
#   text    synopses with placeholders (INPUT, N): not commands
# A block right after a line `<!-- not run by the README test: WHY -->` is left out (the
# reasons are printed). A block of any other language, or without one, fails the test.
#   check_readme.sh PSOPLAN SOURCE_DIR WORK_DIR
set -u
PSOPLAN=$1 SOURCE=$2 WORK=$3
fail() { echo "FAIL [readme]: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK/bin" && cd "$WORK" || exit 1
cp -r "$SOURCE/data" data
ln -sf "$PSOPLAN" bin/psoplan
export PATH="$WORK/bin:$PATH"

# blocks/NNN.LANG, one per fenced block; skipped.txt: the left-out blocks and why
/usr/bin/python3 - "$SOURCE/README.md" <<'PY' || fail "README.md: a code block without a known language"
import os, re, sys
known = {"sh", "json", "wkt", "python", "cpp", "cmake", "text"}
lines = open(sys.argv[1], encoding="utf-8").read().split("\n")
os.makedirs("blocks")
skipped, n, i, bad = [], 0, 0, False
while i < len(lines):
    m = re.match(r"^```(\S*)\s*$", lines[i])
    if not m:
        i += 1
        continue
    lang, start = m.group(1), i + 1
    end = next(j for j in range(start, len(lines)) if lines[j].startswith("```"))
    why = re.match(r"^<!-- not run by the README test: (.+) -->$", lines[i - 1]) if i else None
    if lang not in known:
        print(f"README.md:{i + 1}: block of language '{lang}' (expected one of {sorted(known)})", file=sys.stderr)
        bad = True
    elif why:
        skipped.append(f"README.md:{i + 1}: {lang}: {why.group(1)}")
    else:
        n += 1
        with open(f"blocks/{n:03d}.{lang}", "w", encoding="utf-8") as f:
            f.write("\n".join(lines[start:end]) + "\n")
        with open(f"blocks/{n:03d}.line", "w") as f:
            f.write(str(i + 1))
    i = end + 1
open("skipped.txt", "w").write("".join(s + "\n" for s in skipped))
sys.exit(1 if bad else 0)
PY

ran=0
for block in blocks/*.sh blocks/*.json blocks/*.wkt; do
  [ -e "$block" ] || continue
  where="README.md:$(cat "${block%.*}.line")"
  case $block in
  *.sh)
    # a line ending in a backslash goes on on the next one: one command
    sed -e ':a' -e '/\\$/N; s/\\\n//; ta' "$block" >"$block.joined"
    while IFS= read -r cmd; do
      [ -z "${cmd%%#*}" ] && continue
      bash -c "$cmd" >out.txt 2>err.txt
      rc=$?
      [ $rc = 0 ] || { cat err.txt >&2; fail "$where: exits $rc: $cmd"; }
      ran=$((ran + 1))
    done <"$block.joined" ;;
  *.json)
    psoplan plan "$block" >out.txt 2>err.txt || { cat err.txt >&2; fail "$where: the scenario does not plan"; }
    ran=$((ran + 1)) ;;
  *.wkt)
    psoplan validate data/env1.json "$block" >out.txt 2>err.txt
    rc=$?
    [ $rc = 0 ] || [ $rc = 1 ] || { cat err.txt >&2; fail "$where: the WKT is not read (exit $rc)"; }
    ran=$((ran + 1)) ;;
  esac
done
# the Usage section alone has more than 10 commands: far fewer means the blocks were not found
[ -n "${README_SELF_TEST:-}" ] || [ $ran -ge 20 ] || fail "only $ran README commands and blocks ran"
[ -s skipped.txt ] && sed 's/^/not run here: /' skipped.txt
# the test can fail: a README whose command does not run, and one with an unknown block, fail it
if [ -z "${README_SELF_TEST:-}" ]; then
  for broken in 'psoplan plan data/no-such-file.json' 'psoplan plan data/env1.json \
  --no-such-flag'; do
    mkdir -p "$WORK/broken" && cp -r "$SOURCE/data" "$WORK/broken/" 2>/dev/null
    printf '# x\n\n```sh\npsoplan planners\n%s\n```\n' "$broken" >"$WORK/broken/README.md"
    README_SELF_TEST=1 bash "$0" "$PSOPLAN" "$WORK/broken" "$WORK/broken-run" >/dev/null 2>&1 &&
      fail "the README test passes a README whose command fails: $broken"
  done
  printf '# x\n\n```bash\npsoplan planners\n```\n' >"$WORK/broken/README.md"
  README_SELF_TEST=1 bash "$0" "$PSOPLAN" "$WORK/broken" "$WORK/broken-run" >/dev/null 2>&1 &&
    fail "the README test passes a block of an unknown language"
fi
echo "ran $ran README commands and blocks"
