#!/usr/bin/env bash
# Bad input to the studio (ground rules: one clear error line naming the file, a non-zero exit,
# nothing half-written): a model that does not load, given on the command line to a --screenshot
# run (it loads off the UI thread: the error arrives later, and still ends the run), and a script
# whose "open" names such a model (the step fails, the script fails, the exit is non-zero); bad
# composition files.
source "$(dirname "$0")/common.sh"
printf 'v 0 0 0\nthis is not an OBJ line\nf 1 2 9\n' > broken.obj
printf 'solid nothing\nendsolid\n' > empty.stl

set +e
studio broken.obj --no-restore --session-dir "$OUT/s1" --screenshot shot.png > out1.log 2>&1
rc=$?
set -e
[[ $rc -ne 0 ]] || fail "a model that does not load: exit 0"
grep -q "broken.obj" out1.log || { cat out1.log >&2; fail "the error does not name broken.obj"; }
# The studio's lines: xvfb-run's own (now and then "problem while cleaning up temporary
# directory", when its Xvfb is still going down as the studio exits at once) are not the studio's.
grep -v '^xvfb-run: ' out1.log > studio1.log || true
[[ $(wc -l < studio1.log) -eq 1 ]] || { cat out1.log >&2; fail "not one line: the error alone"; }
[[ ! -e shot.png ]] || fail "a screenshot was written for a model that did not load"

printf '{"step": "open", "path": "%s"}\n{"step": "wait_idle"}\n{"step": "quit"}\n' "$OUT/empty.stl" > open_bad.script
set +e
studio --no-restore --session-dir "$OUT/s2" --script open_bad.script > out2.log 2>&1
rc=$?
set -e
[[ $rc -ne 0 ]] || { cat out2.log >&2; fail "a script whose open fails: exit 0"; }
grep -q "open_bad.script:1: open: .*empty.stl" out2.log || { cat out2.log >&2; fail "the error does not name the script line and the model"; }
echo "PASS: bad models end a non-interactive run with one error naming the file and a non-zero exit"

# A composition with a bad field, and one whose photo is gone: one error naming the file (and the
# field's line), a non-zero exit, and the file left as it was.
printf '{\n  "format": "stylefocus-composition",\n  "version": 1,\n  "input": "p.png",\n  "styles": ["original", "blurr"]\n}\n' > bad_look.json
cp bad_look.json bad_look.before
printf '{"format": "stylefocus-composition", "version": 1, "input": "gone.png"}\n' > gone_look.json
for c in "bad_look.json:5: styles\[1\]: unknown style \"blurr\"" "gone_look.json: input \".*gone.png\": no such file"; do
  file=${c%%:*}
  set +e
  studio "$file" --no-restore --session-dir "$OUT/s_$file" --screenshot shot.png > out3.log 2>&1
  rc=$?
  set -e
  [[ $rc -ne 0 ]] || fail "$file: exit 0"
  grep -v '^xvfb-run: ' out3.log > studio3.log || true
  grep -q "$c" studio3.log || { cat out3.log >&2; fail "$file: the error does not read \"$c\""; }
  [[ $(wc -l < studio3.log) -eq 1 ]] || { cat out3.log >&2; fail "$file: not one line: the error alone"; }
  [[ ! -e shot.png ]] || fail "$file: a screenshot was written"
done
cmp bad_look.json bad_look.before || fail "the bad composition was changed"
echo "PASS: a bad composition, or one whose photo is gone, is one error naming the file and a non-zero exit"
