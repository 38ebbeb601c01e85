#!/usr/bin/python3
"""The paper's Fig. 3 under both forms of the fractional law (docs/model.md, "The fractional law"):
each examples/paper/fig3-a*.yaml run as written (overlap: vector, the paper's eq. 5) and with
overlap: normal, and their contacts and clusters side by side in a CSV.

    /usr/bin/python3 examples/paper/forms.py FRACDEM OUT_DIR RESULT.csv
"""
import csv
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(fracdem, src, form, out):
    text = open(src).read().replace("overlap: vector", f"overlap: {form}")
    path = os.path.join(out, os.path.basename(src).replace(".yaml", f"-{form}.yaml"))
    folder = path[:-5]
    with open(path, "w") as f:
        f.write(text)
    subprocess.run([fracdem, "run", path, "-o", folder, "--quiet"], check=True)
    return folder


def summary(folder):
    contacts = list(csv.DictReader(open(os.path.join(folder, "contacts.csv"))))
    clusters = list(csv.DictReader(open(os.path.join(folder, "clusters.csv"))))
    last = list(csv.DictReader(open(os.path.join(folder, "trajectory.csv"))))[-1]["t"]  # the run's end
    rows = []
    for c in contacts:
        begin = float(c["begin"])
        held = c["end"] == ""
        rows.append((int(c["i"]) + 1, int(c["j"]) + 1, begin, None if held else float(c["end"]) - begin))
    groups = sorted("{" + ", ".join(str(int(m) + 1) for m in r["members"].split()) + "}"
                    for r in clusters if r["t"] == last)
    return rows, groups


def main():
    fracdem, out, result = sys.argv[1:4]
    os.makedirs(out, exist_ok=True)
    lines = []
    for a in ("0.012", "0.5", "0.91"):
        src = os.path.join(HERE, f"fig3-a{a}.yaml")
        for form in ("vector", "normal"):
            rows, groups = summary(run(fracdem, src, form, out))
            for i, j, begin, duration in rows:
                lines.append([a, form, f"{i}-{j}", f"{begin * 1e3:.4f}",
                              "held" if duration is None else f"{duration * 1e3:.4f}", " ".join(groups) or "none"])
    with open(result, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["alpha", "overlap", "pair", "begin_ms", "duration_ms", "clusters_at_end"])
        w.writerows(lines)
    for line in lines:
        print(",".join(line))


if __name__ == "__main__":
    main()
