#!/usr/bin/env bash
# clang-tidy with the agreed check set (.clang-tidy) on the project's own C++ sources, using the
# compile commands of build/ (configure it first: tools/setup.sh). Any finding fails the run.
#
# The whole tree (~230 files; Eigen/Ceres/OpenCV headers parsed per file) takes far longer than
# a CI step can afford on 2 cores, so by default only the .cpp files changed in a commit range
# are checked (a changed header selects the .cpp files of the same name):
#   tools/clang_tidy.sh                 files changed in HEAD~1..HEAD plus uncommitted changes
#   tools/clang_tidy.sh --since REV     files changed in REV..HEAD plus uncommitted changes
#   tools/clang_tidy.sh --readers       the readers of outside data (fixed subset, issue #13)
#   tools/clang_tidy.sh --all           every .cpp in build/compile_commands.json
#   tools/clang_tidy.sh FILE...         the given files
# Environment: GF_TIDY_JOBS (parallel clang-tidy processes, default 2), GF_TIDY_BUILD (build dir).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
bdir="${GF_TIDY_BUILD:-$here/build}"
jobs="${GF_TIDY_JOBS:-2}"
tidy=$(command -v clang-tidy-14 || command -v clang-tidy || true)
[ -n "$tidy" ] || { echo "clang_tidy.sh: clang-tidy not installed (tools/setup.sh installs it)" >&2; exit 2; }
[ -f "$bdir/compile_commands.json" ] || { echo "clang_tidy.sh: no $bdir/compile_commands.json (run tools/setup.sh)" >&2; exit 2; }

# Sources known to the build (relative paths), one per line.
known=$(/usr/bin/python3 -c 'import json,sys,os
root=sys.argv[2]
for e in json.load(open(sys.argv[1])):
    f=os.path.relpath(os.path.join(e["directory"], e["file"]), root)
    if not f.startswith(".."): print(f)' "$bdir/compile_commands.json" "$here" | sort -u)

changed_since() {  # $1 = base revision
  { git diff --name-only "$1" HEAD; git diff --name-only HEAD; } | sort -u | while read -r f; do
    case "$f" in
      *.cpp) echo "$f" ;;
      *.hpp) echo "${f%.hpp}.cpp" ;;
    esac
  done
}

mode="${1:---since}"
case "$mode" in
  --all) files=$known ;;
  --readers) files=$(grep -E '^(estimator/io/|estimator/gnss/(rinex_|gnss_epoch_csv)|estimator/[a-z_]+/[a-z_]+_options\.cpp|scenarios/core/|fuzz/)' <<<"$known" || true) ;;
  --since) base="${2:-HEAD~1}"
           if ! git rev-parse -q --verify "$base^{commit}" >/dev/null; then
             echo "clang_tidy.sh: no revision $base (shallow clone?): checking uncommitted changes only"
             base=HEAD
           fi
           files=$(changed_since "$base" | grep -Fxf <(echo "$known") || true) ;;
  -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
  *) files=$(printf '%s\n' "$@") ;;
esac
n=$(grep -c . <<<"$files" || true)
if [ "$n" = 0 ]; then echo "clang_tidy.sh: no files to check"; exit 0; fi

start=$(date +%s)
log=$(mktemp)
# The build's precompiled headers (GF_PCH) are GCC's: clang-tidy reads the sources without them
# (so a missing include is still found), from a copy of the compile commands.
db=$(mktemp -d)
/usr/bin/python3 -c 'import json,re,sys
db=json.load(open(sys.argv[1]))
for e in db:
    if "command" in e: e["command"]=re.sub(r"\s-include\s+\S*cmake_pch\.hxx|\s-Winvalid-pch", "", e["command"])
    if "arguments" in e:
        a=e["arguments"]; out=[]; skip=False
        for i,x in enumerate(a):
            if skip: skip=False; continue
            if x=="-Winvalid-pch": continue
            if x=="-include" and i+1<len(a) and a[i+1].endswith("cmake_pch.hxx"): skip=True; continue
            out.append(x)
        e["arguments"]=out
json.dump(db,open(sys.argv[2],"w"))' "$bdir/compile_commands.json" "$db/compile_commands.json"
set +e
# One process per file, GF_TIDY_JOBS at a time; every finding is an error.
xargs -P "$jobs" -n 1 "$tidy" -p "$db" --quiet --warnings-as-errors='*' <<<"$files" >"$log" 2>&1
rc=$?
set -e
grep -E '(warning|error):' "$log" | grep -v 'warnings generated' | sort -u || true
findings=$(grep -cE '(warning|error): .*\[[a-z-]+.*\]$' "$log" || true)
echo "clang_tidy.sh: $n file(s), $findings finding(s), $(( $(date +%s) - start )) s"
rm -rf "$log" "$db"
[ $rc -eq 0 ] || exit 1
