#!/usr/bin/env bash
# grade.sh: grade a folder of students' renders against Rayster, in parallel, into one CSV
# (docs/grading.md).
#
#   scripts/grade.sh ASSIGNMENT SUBMISSIONS [-o OUT] [-j JOBS] [--as raster|raycast]
#                    [--rayster PATH]
#
# ASSIGNMENT  a text file, one scene per line: NAME SCENE [FLAGS...], e.g.
#               overlap   /usr/share/rayster/scenes/overlap.json --size 320x240 --shading phong
#             (NAME is the image's file name without extension, SCENE relative to the
#             assignment file or absolute, FLAGS what the students were given: --size,
#             --shading, --cull); blank lines and lines starting with # are skipped.
# SUBMISSIONS a folder with one folder per student, holding NAME.png or NAME.exr per scene.
# OUT         where the reports go (default: grades/): OUT/STUDENT/NAME/against.json, ... and
#             OUT/grades.csv with one row per student and scene:
#               student,scene,verdict,diagnosis,mismatches,max_levels,report
#             verdict: pass, fail, missing (no image) or bad-input (exit 2: the message is in
#             the diagnosis column, e.g. the image's size is not the scene's).
# JOBS        parallel runs (default: the number of cores).
#
# Exit code 0 when every row is a pass, 1 otherwise, 2 for bad arguments.
set -euo pipefail

usage() {
  sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

out=grades
jobs=$(nproc)
as=""
rayster=""
positional=()
while [ $# -gt 0 ]; do
  case "$1" in
    -o) out="$2"; shift 2 ;;
    -j) jobs="$2"; shift 2 ;;
    --as) as="$2"; shift 2 ;;
    --rayster) rayster="$2"; shift 2 ;;
    -h|--help) usage ;;
    -*) echo "grade.sh: unknown option $1" >&2; exit 2 ;;
    *) positional+=("$1"); shift ;;
  esac
done
[ ${#positional[@]} -eq 2 ] || usage
assignment="${positional[0]}"
submissions="${positional[1]}"
[ -f "$assignment" ] || { echo "grade.sh: $assignment: no such assignment file" >&2; exit 2; }
[ -d "$submissions" ] || { echo "grade.sh: $submissions: no such folder" >&2; exit 2; }
case "$as" in ""|raster|raycast) ;; *) echo "grade.sh: --as: raster or raycast" >&2; exit 2 ;; esac
if [ -z "$rayster" ]; then
  here="$(cd "$(dirname "$0")/.." && pwd)"
  if [ -x "$here/build/release/rayster" ]; then rayster="$here/build/release/rayster"
  else rayster="$(command -v rayster || true)"; fi
fi
[ -x "$rayster" ] || { echo "grade.sh: no rayster program (give --rayster PATH)" >&2; exit 2; }
assignment_dir="$(cd "$(dirname "$assignment")" && pwd)"
mkdir -p "$out"

# One task per student and scene: STUDENT<TAB>NAME<TAB>SCENE<TAB>FLAGS.
tasks="$out/.tasks"
: > "$tasks"
while read -r name scene flags; do
  case "$name" in ""|\#*) continue ;; esac
  case "$scene" in /*) ;; *) scene="$assignment_dir/$scene" ;; esac
  for student_dir in "$submissions"/*/; do
    student="$(basename "$student_dir")"
    printf '%s\t%s\t%s\t%s\n' "$student" "$name" "$scene" "$flags" >> "$tasks"
  done
done < "$assignment"

grade_one() {
  local student name scene flags image dir rc row
  IFS=$'\t' read -r student name scene flags <<< "$1"
  dir="$GRADE_OUT/$student/$name"
  mkdir -p "$GRADE_OUT/$student"
  image=""
  for ext in png exr PNG EXR; do
    [ -f "$GRADE_SUBMISSIONS/$student/$name.$ext" ] && image="$GRADE_SUBMISSIONS/$student/$name.$ext" && break
  done
  if [ -z "$image" ]; then
    printf '%s,%s,missing,,,,\n' "$student" "$name" > "$dir.row"
    return 0
  fi
  mkdir -p "$dir"
  rc=0
  # shellcheck disable=SC2086  # FLAGS are words on purpose
  "$GRADE_RAYSTER" compare "$scene" $flags --against "$image" ${GRADE_AS:+--as "$GRADE_AS"} \
    --out "$dir" -q 2> "$dir/stderr.txt" || rc=$?
  if [ "$rc" -eq 2 ]; then
    row="$(/usr/bin/python3 -c 'import csv, sys; csv.writer(sys.stdout, lineterminator="").writerow(sys.argv[1:])' \
      "$student" "$name" bad-input "$(head -n 1 "$dir/stderr.txt")" "" "" "")"
  else
    row="$(/usr/bin/python3 - "$student" "$name" "$dir" <<'EOF'
import csv, json, sys
student, name, folder = sys.argv[1:4]
r = json.load(open(folder + "/against.json"))
csv.writer(sys.stdout, lineterminator="").writerow(
    [student, name, r["verdict"], r["diagnosis_key"], r["pixels"]["mismatches"],
     round(r["max_levels"]), folder + "/against.json"])
EOF
)"
  fi
  printf '%s\n' "$row" > "$dir.row"
}
export -f grade_one
export GRADE_OUT="$out" GRADE_SUBMISSIONS="$submissions" GRADE_RAYSTER="$rayster" GRADE_AS="$as"
tr '\n' '\0' < "$tasks" | xargs -0 -r -P "$jobs" -I{} bash -c 'grade_one "$1"' _ {}

csv="$out/grades.csv"
{
  echo "student,scene,verdict,diagnosis,mismatches,max_levels,report"
  while IFS=$'\t' read -r student name _; do cat "$out/$student/$name.row"; done < "$tasks"
} > "$csv.tmp"
mv "$csv.tmp" "$csv"
rm -f "$tasks"
total=$(($(wc -l < "$csv") - 1))
passed=$(grep -c ',pass,' "$csv" || true)
echo "grade.sh: $passed of $total passed; $csv"
[ "$passed" -eq "$total" ]
