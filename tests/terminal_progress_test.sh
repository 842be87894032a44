#!/usr/bin/env bash
# `pendular run` on a terminal (a pseudo-terminal made by script(1)): the progress bar
# and the log lines must not run into each other, and no bar is drawn again after the
# run's "run finished" line. The output is played back as a terminal shows it (\r returns to the
# start of the line, characters overwrite), and each line on screen checked.
#   tests/terminal_progress_test.sh PENDULAR_BIN SOURCE_DIR WORK_DIR
set -euo pipefail
bin=$1; src=$2; work=$3
rm -rf "$work"; mkdir -p "$work"
cat > "$work/scene.yaml" <<YAML
base: $src/configs/quickstart-dry.yaml
particles: {generate: {count: 300}}
threads: 1
stages:
  - {type: radius-expansion, friction: 0.0, growth_steps: 2000, relax_steps: 500}
  - {type: isotropic-compression, stress: 10 kPa, max_strain_rate: 100, friction_after: 0.5,
     stress_tolerance: 0.02, unbalanced_force_tolerance: 0.05, kinetic_energy_tolerance: 1e-4,
     check_interval: 500, hold_samples: 3, max_steps: 20000}
  - {type: triaxial-compression, lateral_stress: 10 kPa, strain_rate: 150, max_axial_strain: 0.01}
output: {sample_interval: 500}
YAML
script -qec "$bin run $work/scene.yaml --out $work/out" /dev/null > "$work/terminal.txt"
/usr/bin/python3 - "$work/terminal.txt" <<'PY'
import re, sys
raw = open(sys.argv[1], "rb").read().decode("utf-8", "replace")
raw = re.sub(r"\x1b\[[0-9;]*m", "", raw)  # colours
screen = []
for line in raw.replace("\r\n", "\n").split("\n"):
    buf, col = [], 0
    for ch in line:
        if ch == "\r":
            col = 0
            continue
        if col < len(buf): buf[col] = ch
        else: buf.append(ch)
        col += 1
    screen.append("".join(buf).rstrip())
screen = [s for s in screen if s]
ok = True
def check(cond, what):
    global ok
    print(("PASS " if cond else "FAIL ") + what)
    ok = ok and cond
bar = re.compile(r"steps/s")
log = re.compile(r"\[\d\d:\d\d:\d\d\.\d{3}\] \[")
mixed = [s for s in screen if bar.search(s) and log.search(s)]
check(not mixed, f"no line on screen holds both the bar and a log line ({len(mixed)}: {mixed[:2]})")
starts = [s for s in screen if log.search(s) and not log.match(s)]
check(not starts, f"every log line begins its line on screen ({starts[:2]})")
check(any("run finished" in s for s in screen), "the run's last log line is on screen")
end = max((k for k, s in enumerate(screen) if "run finished" in s), default=len(screen))
after = [s for s in screen[end + 1:] if bar.search(s)]
check(not after, f"no bar drawn again after it ({after[:1]})")
check(sum(1 for s in screen if "stage " in s and "begins" in s) == 3, "the three stages' lines are on screen")
sys.exit(0 if ok else 1)
PY
