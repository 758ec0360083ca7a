#!/usr/bin/env python3
"""seaway-green end to end: the CSV contract of --help, rows piped through the real binary.

Usage: seaway_green_cli_test.py SEAWAY_GREEN

Checks --help and unknown options, the output header and formatting, header/blank/whitespace
handling of the input, and for every kind of bad row: the exact message on stderr (with the
physical line number), exit code 2, the rows before the bad line written (also across the
tool's internal batches) and nothing for the bad line or after it.
"""
import math
import subprocess
import sys

OUTPUT_HEADER = "R,Z,t,G,dG_dR,dG_dZ,dG_dt"
failures = []


def run(binary, stdin_text, args=()):
    return subprocess.run([binary, *args], input=stdin_text.encode(), capture_output=True,
                          timeout=60)


def check(name, condition, detail=""):
    if not condition:
        failures.append(f"{name}: {detail}")
        print(f"FAIL {name}: {detail}")


def check_ok_rows(name, result, n_rows):
    out = result.stdout.decode().splitlines()
    check(name + " exit code", result.returncode == 0, f"{result.returncode} {result.stderr!r}")
    check(name + " stderr", result.stderr == b"", repr(result.stderr))
    check(name + " header", out[:1] == [OUTPUT_HEADER], repr(out[:1]))
    check(name + " row count", len(out) - 1 == n_rows, f"{len(out) - 1} rows, expected {n_rows}")
    return out[1:]


def test_help(binary):
    for flag in ("--help", "-h"):
        r = run(binary, "", [flag])
        text = r.stdout.decode()
        check(f"{flag} exit code", r.returncode == 0, str(r.returncode))
        for needle in ("R,Z,t", OUTPUT_HEADER, "%.17g", "exit code 2", "stand", "g = 9.81"):
            check(f"{flag} mentions {needle!r}", needle in text, text[:200])
    r = run(binary, "", ["--bogus"])
    check("unknown option exit code", r.returncode == 2, str(r.returncode))
    check("unknown option message", b"unknown argument '--bogus'" in r.stderr, repr(r.stderr))
    check("unknown option no output", r.stdout == b"", repr(r.stdout))


def test_good_input(binary):
    check_ok_rows("empty input", run(binary, ""), 0)
    check_ok_rows("only a header", run(binary, "R,Z,t\n"), 0)
    rows = check_ok_rows("header, blanks, whitespace, CRLF, no final newline",
                         run(binary, "\n  \nR, Z, t\r\n1,-2,3\r\n\n \t1.5 , -0.5 ,\t0.25\r\n0,-1,0"),
                         3)
    if len(rows) == 3:
        fields = [row.split(",") for row in rows]
        check("echo of R,Z,t", [f[:3] for f in fields] == [["1", "-2", "3"], ["1.5", "-0.5", "0.25"],
                                                          ["0", "-1", "0"]], repr(fields))
        check("7 columns", all(len(f) == 7 for f in fields), repr(fields))
        values = [float(v) for f in fields for v in f]
        check("finite values", all(math.isfinite(v) for v in values), repr(rows))
        # t = 0: G^F = 0 and dG/dt = (g / r'^2) F_beta(mu, 0) = (g / r'^2) 2 mu (F_beta = 2 P_1).
        G0, dGdt0 = float(fields[2][3]), float(fields[2][6])
        check("t = 0: G = 0", abs(G0) <= 1e-12, repr(rows[2]))
        check("t = 0: dG_dt = 2 g mu / r'^2", abs(dGdt0 - 2 * 9.81) <= 1e-6 * 2 * 9.81, repr(rows[2]))
    no_header = check_ok_rows("no header", run(binary, "1,-2,3\n"), 1)
    check("same row with and without header", no_header[:1] == rows[:1], f"{no_header} {rows}")
    big = "".join(f"{1 + k % 17},{-0.5 - k % 5},{0.05 * (1 + k % 100)}\n" for k in range(5000))
    check_ok_rows("5000 rows (several batches)", run(binary, big), 5000)
    # Z = 0 with R > 0 (on the free surface, mu = 0) is a valid point.
    check_ok_rows("Z = 0, R > 0", run(binary, "2,0,1\n"), 1)


# (name, bad line, exact message with {n} for the line number)
BAD_ROWS = [
    ("too few fields", "1,-2", "stdin:{n}: expected 3 fields R,Z,t, found 2"),
    ("too many fields", "1,-2,3,4", "stdin:{n}: expected 3 fields R,Z,t, found 4"),
    ("empty field", "1,,3", "stdin:{n}: field 2 (Z) is empty"),
    ("not a number", "1,-2,abc", "stdin:{n}: field 3 (t): 'abc' is not a number"),
    ("second header", "R,Z,t", "stdin:{n}: field 1 (R): 'R' is not a number"),
    ("infinite", "inf,-2,3", "stdin:{n}: field 1 (R): inf is not finite"),
    ("nan", "1,nan,3", "stdin:{n}: field 2 (Z): nan is not finite"),
    ("overflow", "1,-2,1e400", "stdin:{n}: field 3 (t): 1e400 is outside the range of a double"),
    ("R < 0", "-1,-2,3",
     "stdin:{n}: field 1 (R): -1 is negative (R is a horizontal distance, R must be >= 0)"),
    ("Z > 0", "1,0.5,3", "stdin:{n}: field 2 (Z): 0.5 is above the free surface (Z must be <= 0)"),
    ("t < 0", "1,-2,-0.1",
     "stdin:{n}: field 3 (t): -0.1 is negative (t is the time since the impulse, t must be >= 0)"),
    ("r' = 0", "0,0,1",
     "stdin:{n}: R = 0 and Z = 0: r' = sqrt(R^2 + Z^2) = 0, where G^F has no limit (both points "
     "on the free surface at the same horizontal position)"),
]


def test_bad_rows(binary):
    good = "1,-2,3\n"
    for name, bad, message in BAD_ROWS:
        # Line 1 header, 2 good, 3 blank, 4 good, 5 bad, 6 good: two rows stand, none after.
        text = "R,Z,t\n" + good + "\n" + good + bad + "\n" + good
        r = run(binary, text)
        out = r.stdout.decode().splitlines()
        check(f"{name}: exit code", r.returncode == 2, str(r.returncode))
        check(f"{name}: message", r.stderr.decode() == message.format(n=5) + "\n",
              f"{r.stderr.decode()!r} != {message.format(n=5)!r}")
        check(f"{name}: rows before stand, none after", out[:1] == [OUTPUT_HEADER] and len(out) == 3,
              repr(out))
    # A bad first line (no header allowed to swallow it), and a bad line after several batches.
    r = run(binary, "1,Z,t\n" + good)
    check("bad first line: message", r.stderr.decode() == "stdin:1: field 2 (Z): 'Z' is not a number\n",
          repr(r.stderr))
    check("bad first line: no rows", r.stdout.decode().splitlines() == [OUTPUT_HEADER],
          repr(r.stdout))
    r = run(binary, good * 4999 + "1,2,3\n" + good * 10)
    out = r.stdout.decode().splitlines()
    check("bad line 5000: exit code", r.returncode == 2, str(r.returncode))
    check("bad line 5000: message", r.stderr.decode().startswith("stdin:5000: field 2 (Z): 2 is above"),
          repr(r.stderr))
    check("bad line 5000: 4999 rows stand", len(out) == 5000, f"{len(out) - 1} rows")


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    binary = sys.argv[1]
    test_help(binary)
    test_good_input(binary)
    test_bad_rows(binary)
    print(f"{'FAILED' if failures else 'passed'}: {len(failures)} failed checks")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
