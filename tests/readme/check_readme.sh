#!/usr/bin/env bash
# Every code block of README.md and docs/*.md runs as written (issue 22, item 6; issue 23, item 6),
# from a folder laid out as the repository root: a copy of data/ (nothing else: a block may use
# only what data/ ships) and psoplan on PATH. Every relative link of those files, and its #anchor,
# must lead somewhere (a file that exists, a heading of the file it names).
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
SELF=$(cd "$(dirname "$0")" && pwd)/$(basename "$0")  # the self-tests run it again from $WORK
fail() { echo "FAIL [readme]: $*" >&2; exit 1; }
rm -rf "$WORK" && mkdir -p "$WORK/bin" && cd "$WORK" || exit 1
cp -r "$SOURCE/data" data
ln -sf "$PSOPLAN" bin/psoplan
export PATH="$WORK/bin:$PATH"

# blocks/NNN.LANG, one per fenced block; skipped.txt: the left-out blocks and why
/usr/bin/python3 - "$SOURCE" <<'PY' || fail "a code block without a known language, or a link that leads nowhere"
import glob, os, re, sys
known = {"sh", "json", "wkt", "python", "cpp", "cmake", "text"}
root = sys.argv[1]
files = ["README.md"] + sorted(os.path.relpath(f, root) for f in glob.glob(os.path.join(root, "docs", "*.md")))
os.makedirs("blocks")
skipped, n, bad = [], 0, False


def slug(heading):
    # GitHub's anchor of a heading: lower case, punctuation dropped, spaces to hyphens
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


def anchors(path):
    found, seen, fenced = set(), {}, False
    for line in open(path, encoding="utf-8"):
        fenced ^= line.startswith("```")
        m = None if fenced else re.match(r"^#+ (.*)$", line)
        if m:
            a = slug(m.group(1))
            found.add(a if a not in seen else f"{a}-{seen[a]}")
            seen[a] = seen.get(a, 0) + 1
    return found


def check_links(name, text):
    global bad
    prose = re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)
    prose = re.sub(r"`[^`\n]*`", "", prose)
    for target in re.findall(r"\]\(([^)\s]+)\)", prose):
        if re.match(r"^[a-z]+:", target):
            continue
        path, _, anchor = target.partition("#")
        full = os.path.normpath(os.path.join(root, os.path.dirname(name), path)) if path else os.path.join(root, name)
        if not os.path.exists(full):
            print(f"{name}: link to {target}: no such file", file=sys.stderr)
            bad = True
        elif anchor and (not full.endswith(".md") or anchor not in anchors(full)):
            print(f"{name}: link to {target}: no heading #{anchor} there", file=sys.stderr)
            bad = True


for name in files:
    text = open(os.path.join(root, name), encoding="utf-8").read()
    check_links(name, text)
    lines = text.split("\n")
    i = 0
    while i < len(lines):
        m = re.match(r"^```(\S*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        lang, start = m.group(1), i + 1
        end = next(j for j in range(start, len(lines)) if lines[j].startswith("```"))
        why = re.match(r"^<!-- not run by the README test: (.+) -->$", lines[i - 1]) if i else None
        if lang not in known:
            print(f"{name}:{i + 1}: block of language '{lang}' (expected one of {sorted(known)})", file=sys.stderr)
            bad = True
        elif why:
            skipped.append(f"{name}:{i + 1}: {lang}: {why.group(1)}")
        else:
            n += 1
            with open(f"blocks/{n:03d}.{lang}", "w", encoding="utf-8") as f:
                f.write("\n".join(lines[start:end]) + "\n")
            with open(f"blocks/{n:03d}.line", "w") as f:
                f.write(f"{name}:{i + 1}")
        i = end + 1
open("skipped.txt", "w").write("".join(s + "\n" for s in skipped))
sys.exit(1 if bad else 0)
PY

ran=0
for block in blocks/*.sh blocks/*.json blocks/*.wkt; do
  [ -e "$block" ] || continue
  where=$(cat "${block%.*}.line")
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
[ -n "${README_SELF_TEST:-}" ] || [ $ran -ge 20 ] || fail "only $ran commands and blocks of README.md and docs/*.md ran"
[ -s skipped.txt ] && sed 's/^/not run here: /' skipped.txt
# the test can fail: a README or docs file whose command does not run, one with an unknown block,
# and one with a link that leads nowhere, fail it
if [ -z "${README_SELF_TEST:-}" ]; then
  broken_run() {  # broken_run WHY: the self-test on $WORK/broken must fail
    README_SELF_TEST=1 bash "$SELF" "$PSOPLAN" "$WORK/broken" "$WORK/broken-run" >/dev/null 2>&1 &&
      fail "the README test passes $1"
    rm -rf "$WORK/broken"
  }
  for broken in 'psoplan plan data/no-such-file.json' 'psoplan plan data/env1.json \
  --no-such-flag'; do
    mkdir -p "$WORK/broken" && cp -r "$SOURCE/data" "$WORK/broken/" 2>/dev/null
    printf '# x\n\n```sh\npsoplan planners\n%s\n```\n' "$broken" >"$WORK/broken/README.md"
    broken_run "a README whose command fails: $broken"
  done
  mkdir -p "$WORK/broken/docs" && cp -r "$SOURCE/data" "$WORK/broken/"
  printf '# x\n\n[cli](docs/cli.md)\n' >"$WORK/broken/README.md"
  printf '# cli\n\n```sh\npsoplan plan data/env1.json --no-such-flag\n```\n' >"$WORK/broken/docs/cli.md"
  broken_run "a docs file whose command fails"
  mkdir -p "$WORK/broken" && printf '# x\n\n```bash\npsoplan planners\n```\n' >"$WORK/broken/README.md"
  broken_run "a block of an unknown language"
  for link in 'docs/none.md' 'README.md#no-such-heading' '#x-z'; do
    mkdir -p "$WORK/broken" && printf '# x y\n\nSee [there](%s).\n' "$link" >"$WORK/broken/README.md"
    broken_run "a link that leads nowhere: $link"
  done
  # and one that leads somewhere passes (the self-test can pass)
  mkdir -p "$WORK/broken" && printf '# x y\n\nSee [there](#x-y) and [here](README.md#x-y).\n' >"$WORK/broken/README.md"
  README_SELF_TEST=1 bash "$SELF" "$PSOPLAN" "$WORK/broken" "$WORK/broken-run" >/dev/null 2>&1 ||
    fail "the README test fails a README whose links all lead somewhere"
fi
echo "ran $ran commands and blocks of README.md and docs/*.md"
