"""Golden drawings: the example commands of the README, the user guide and Examples give
byte-identical SVG files to the ones committed in Testing/Data/Golden (see cases.txt there).

    TestGoldenDrawings.py ILLUSTRATE DRAWMESH DATA_DIR [--update] [NAME...]

A case whose data file is missing is skipped (and said so). On a difference the new file
is kept beside the build (golden-diff/NAME.svg) and the first differing line is shown;
--update rewrites the golden files instead (after an intended, explained change).
"""
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.normpath(os.path.join(HERE, "..", ".."))
GOLDEN = os.path.join(SRC, "Testing", "Data", "Golden")

args = [a for a in sys.argv[1:] if not a.startswith("--")]
update = "--update" in sys.argv
ILLUSTRATE, DRAWMESH, DATA = (os.path.abspath(a) for a in args[:3])
only = set(args[3:])


def cases():
    with open(os.path.join(GOLDEN, "cases.txt")) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            name, rest = line.split(None, 1)
            yield name, rest


def first_difference(a, b):
    la, lb = a.splitlines(), b.splitlines()
    for i, (x, y) in enumerate(zip(la, lb)):
        if x != y:
            return "line %d:\n  golden: %s\n  now:    %s" % (i + 1, x[:200], y[:200])
    return "lengths differ: %d lines golden, %d now" % (len(la), len(lb))


failures, skipped, compared = [], [], 0
diff_dir = os.path.join(os.getcwd(), "golden-diff")
for name, rest in cases():
    if only and name not in only:
        continue
    words = shlex.split(rest.replace("{SRC}", SRC).replace("{DATA}", DATA).replace("{OUT}", name + ".svg"))
    missing = [w for w in words if w.startswith(DATA) and not os.path.exists(w)]
    if missing:
        skipped.append(name)
        print("skipped %s: %s is missing" % (name, missing[0]))
        continue
    if words[0] == "render":
        command = [ILLUSTRATE] + words + ["-o", name + ".svg", "--quiet"]
    elif words[0] == "@DrawMesh":
        command = [DRAWMESH] + words[1:]
    elif words[0] == "@python":
        command = ["/usr/bin/python3"] + words[1:]
    else:
        sys.exit("cases.txt: %s: unknown program %s" % (name, words[0]))
    with tempfile.TemporaryDirectory() as tmp:
        p = subprocess.run(command, cwd=tmp, capture_output=True, text=True, timeout=300)
        if p.returncode != 0:
            failures.append(name)
            print("FAILED %s: exit %d: %s" % (name, p.returncode, p.stderr.strip()[:500]))
            continue
        outputs = sorted(f for f in os.listdir(tmp) if f.endswith(".svg"))
        if not outputs:
            failures.append(name)
            print("FAILED %s: no SVG written" % name)
            continue
        for out in outputs:
            now = open(os.path.join(tmp, out), "rb").read()
            golden_path = os.path.join(GOLDEN, out)
            if update:
                if not os.path.exists(golden_path) or open(golden_path, "rb").read() != now:
                    shutil.copyfile(os.path.join(tmp, out), golden_path)
                    print("updated", out)
                continue
            compared += 1
            if not os.path.exists(golden_path):
                failures.append(out)
                print("FAILED %s: no golden file %s" % (name, golden_path))
                continue
            golden = open(golden_path, "rb").read()
            if golden != now:
                failures.append(out)
                os.makedirs(diff_dir, exist_ok=True)
                shutil.copyfile(os.path.join(tmp, out), os.path.join(diff_dir, out))
                print("FAILED %s: differs from the golden file (%d vs %d bytes), %s; new file in %s"
                      % (out, len(golden), len(now),
                         first_difference(golden.decode(errors="replace"), now.decode(errors="replace")),
                         diff_dir))

if update:
    print("golden files written to", GOLDEN)
    sys.exit(0)
print("%d drawings compared, %d differ, %d cases skipped" % (compared, len(failures), len(skipped)))
sys.exit(1 if failures else 0)
