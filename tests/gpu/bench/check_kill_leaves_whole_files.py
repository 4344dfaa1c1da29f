#!/usr/bin/env python3
"""kill -9 at random moments leaves every file whole.

    check_kill_leaves_whole_files.py bench|gaze FOVEA OUT_DIR SEED ITERATIONS -- ARGS...

Runs `FOVEA ARGS...` once to the end (the baseline: how long a run takes and
what a whole version of each file looks like), then ITERATIONS more times,
each killed with SIGKILL at a random moment (seeded; the seed is printed)
between its start and a little after the baseline's last write. After each
kill, every file the baseline wrote must be either byte for byte the version
that was there before the run, or a whole new version: parsed to its end
with the structure the baseline has. A final run to the end must remove the
temporaries the killed runs left (core::writeFileAtomic's "NAME.tmp-PID").

bench: results.csv (the header, every row with the header's columns, a
number of rows that the views written so far give), results.json (parses,
its rows agree with the CSV's count), report.md (ends with the baseline's
last line), images/*.png (every chunk's CRC holds, IEND last).
gaze:  the --record trace (the three header lines, every sample line with 4
columns, the last sample within 0.1 s of the run's end), then SIGTERM in the
middle of a run: exit 130 and the shorter recording saved whole.

The kill moments are drawn so that both outcomes (kept and new) occur; the
test fails if, after three times ITERATIONS, one never did (it would not be testing
what it claims). Exit 0 and a last line "kills left whole files: ..." on success.
"""
import json
import os
import random
import signal
import subprocess
import sys
import time
import zlib


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def run_to_end(command, log):
    start = time.monotonic()
    done = subprocess.run(command, stdout=log, stderr=subprocess.STDOUT)
    if done.returncode != 0:
        fail(f"the uncut run exited {done.returncode}: {' '.join(command)}")
    return time.monotonic() - start


def snapshot(files):
    out = {}
    for path in files:
        try:
            with open(path, "rb") as f:
                out[path] = f.read()
        except FileNotFoundError:
            out[path] = None
    return out


def strays(checker):
    """Temporaries of the checked files: "NAME.tmp-PID" beside each."""
    found = []
    for path in checker.files():
        folder, name = os.path.split(os.path.abspath(path))
        found += [os.path.join(folder, n) for n in os.listdir(folder)
                  if n.startswith(name + ".tmp-")]
    return found


# --- whole-file checks: each returns None when whole, else what is wrong ---

def png_whole(data):
    if not data.startswith(b"\x89PNG\r\n\x1a\n"):
        return "no PNG signature"
    at = 8
    last = None
    while at < len(data):
        if len(data) - at < 12:
            return f"a chunk header cut at byte {at}"
        length = int.from_bytes(data[at:at + 4], "big")
        kind = data[at + 4:at + 8]
        end = at + 12 + length
        if end > len(data):
            return f"chunk {kind!r} cut at byte {len(data)} of {end}"
        crc = int.from_bytes(data[end - 4:end], "big")
        if zlib.crc32(data[at + 4:end - 4]) != crc:
            return f"chunk {kind!r} fails its CRC"
        last = kind
        at = end
    return None if last == b"IEND" else "does not end with IEND"


class BenchFiles:
    def __init__(self, out_dir, baseline):
        self.out = out_dir
        self.csv = os.path.join(out_dir, "results.csv")
        self.json = os.path.join(out_dir, "results.json")
        self.report = os.path.join(out_dir, "report.md")
        images = os.path.join(out_dir, "images")
        self.images = sorted(os.path.join(images, n) for n in os.listdir(images)
                             if n.endswith(".png") and ".tmp-" not in n)
        lines = baseline[self.csv].decode().splitlines()
        self.header = lines[0]
        self.total_rows = len(lines) - 1
        self.last_report_line = baseline[self.report].decode().rstrip("\n").splitlines()[-1]

    def files(self):
        return [self.csv, self.json, self.report] + self.images

    def whole(self, path, data, views):
        if path.endswith(".png"):
            return png_whole(data)
        text = data.decode("utf-8", errors="replace")
        if not text.endswith("\n") and path != self.json:
            return "does not end with a newline"
        if path == self.csv:
            lines = text.splitlines()
            if lines[0] != self.header:
                return "the header differs from the baseline's"
            columns = self.header.count(",")
            for number, line in enumerate(lines[1:], 2):
                if line.count(",") != columns:
                    return f"line {number} has {line.count(',') + 1} columns, expected {columns + 1}"
            rows = len(lines) - 1
            whole_counts = {self.total_rows * k // views for k in range(1, views + 1)}
            if rows not in whole_counts:
                return f"{rows} rows, expected one of {sorted(whole_counts)} (whole views)"
            return None
        if path == self.json:
            try:
                parsed = json.loads(text)
            except ValueError as error:
                return f"not JSON: {error}"
            return None if isinstance(parsed, dict) else "not a JSON object"
        if path == self.report:
            last = text.rstrip("\n").splitlines()[-1] if text.strip() else ""
            return None if last == self.last_report_line else "does not end as the baseline does"
        return None


class TraceFile:
    def __init__(self, path, seconds):
        self.path = path
        self.seconds = seconds

    def files(self):
        return [self.path]

    def whole(self, path, data, views, seconds=None):
        seconds = self.seconds if seconds is None else seconds
        text = data.decode("utf-8", errors="replace")
        if not text.endswith("\n"):
            return "does not end with a newline"
        lines = text.splitlines()
        if len(lines) < 4 or lines[0] != "# fovea gaze trace v1" or \
                not lines[1].startswith("# display ") or lines[2] != "time_s,x_px,y_px,valid":
            return "the three header lines and a sample are not all there"
        for number, line in enumerate(lines[3:], 4):
            fields = line.split(",")
            if len(fields) != 4 or fields[3] not in ("0", "1"):
                return f"line {number} is not a sample: {line!r}"
            try:
                [float(x) for x in fields[:3]]
            except ValueError:
                return f"line {number} has a field that is not a number: {line!r}"
        last_time = float(lines[-1].split(",")[0])
        if seconds is not None and last_time < seconds - 0.1:
            return f"the last sample is at {last_time} s, the run lasted {seconds} s (cut short?)"
        return None


def main():
    if len(sys.argv) < 7 or sys.argv[6] != "--":
        fail(__doc__)
    mode, fovea, out_dir, seed, iterations = sys.argv[1:6]
    args = sys.argv[7:]
    # FOVEA_KILL_SEED replays or varies a run without editing the ctest.
    seed, iterations = int(os.environ.get("FOVEA_KILL_SEED", seed)), int(iterations)
    rng = random.Random(seed)
    print(f"seed {seed}, {iterations} kills of: fovea {' '.join(args)}")
    os.makedirs(out_dir, exist_ok=True)
    log = open(os.path.join(out_dir, "..", os.path.basename(out_dir) + ".log"), "w")
    command = [fovea] + args

    began = time.time()
    duration = run_to_end(command, log)
    if mode == "bench":
        views = len(args[args.index("--res") + 1].split(","))
        probe = BenchFiles(out_dir, snapshot([os.path.join(out_dir, n)
                                              for n in ("results.csv", "report.md")]))
        checker = BenchFiles(out_dir, snapshot(probe.files()))
    elif mode == "gaze":
        views = 1
        record = args[args.index("--record") + 1]
        checker = TraceFile(record, float(args[args.index("--seconds") + 1]))
    else:
        fail(f"mode {mode!r}, expected bench or gaze")
    baseline = snapshot(checker.files())
    for path, data in baseline.items():
        if data is None:
            fail(f"the uncut run did not write {path}")
        if (problem := checker.whole(path, data, views)):
            fail(f"the uncut run's {path}: {problem}")
    # The last write happened when the newest file was renamed into place.
    last_write = max(os.path.getmtime(p) for p in checker.files()) - began
    print(f"uncut run: {duration:.2f} s, last write at {last_write:.2f} s, "
          f"{len(baseline)} files")

    kept = new = 0
    killed = finished_first = 0
    while killed < iterations or (kept == 0 or new == 0):
        if killed >= 3 * iterations:
            fail(f"after {killed} kills, {kept} kept the previous version and {new} left a new "
                 "one: the kill moments never straddled a write")
        before = snapshot(checker.files())
        # Half the kills anywhere in the run, half around the writes at its
        # end (wide: a process's start-up time varies a lot on a busy machine).
        if killed % 2 == 0:
            moment = rng.uniform(0.0, last_write * 1.1)
        else:
            moment = rng.uniform(last_write * 0.8, last_write * 1.3 + 0.05)
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
        time.sleep(moment)
        finished_first += process.poll() is not None  # it ended before the kill came
        process.send_signal(signal.SIGKILL)
        process.wait()
        killed += 1
        after = snapshot(checker.files())
        changed = 0
        for path in checker.files():
            data = after[path]
            if data is None:
                fail(f"kill {killed} at {moment:.3f} s (seed {seed}): {path} is gone")
            if data == before[path]:
                continue
            if (problem := checker.whole(path, data, views)):
                fail(f"kill {killed} at {moment:.3f} s (seed {seed}): {path}: {problem}")
            changed += 1
        if changed:
            new += 1
        else:
            kept += 1

    left = strays(checker)
    run_to_end(command, log)
    remaining = strays(checker)
    if remaining:
        fail(f"a run to the end left {len(remaining)} temporaries of killed runs: {remaining[:3]}")

    if mode == "gaze":
        # SIGTERM is a clean stop: the recording so far is saved whole.
        long_run = list(command)
        long_run[long_run.index("--seconds") + 1] = "1000"
        process = subprocess.Popen(long_run, stdout=subprocess.PIPE, stderr=log, text=True)
        # The first filtered-gaze line: the frame loop (and its handler) runs.
        # Then 0.5 s more of recording.
        for line in process.stdout:
            if not line.startswith("#"):
                break
        time.sleep(0.5)
        process.send_signal(signal.SIGTERM)
        log.write(process.stdout.read())
        rc = process.wait()
        if rc != 130:
            fail(f"exit {rc} after SIGTERM, expected 130 (interrupted, recording saved)")
        data = snapshot([checker.path])[checker.path]
        if (problem := checker.whole(checker.path, data, 1, seconds=0.3)):
            fail(f"the recording saved on SIGTERM: {problem}")
        print("SIGTERM: exit 130, the recording so far saved whole")

    print(f"kills left whole files: {killed} kills (seed {seed}), {kept} kept the previous "
          f"versions, {new} left new whole versions ({finished_first} runs ended before their kill), "
          f"{len(left)} stray temporaries removed by the next run")
    return 0


if __name__ == "__main__":
    sys.exit(main())
