"""Generates what the scripted tests read, once: the sample study (seed 0), three cohort
patients (seeds 1-3) and a broken study folder, under $TUMORVIS_TEST_DATA."""
import json
import os
import subprocess
import sys

data = os.environ["TUMORVIS_TEST_DATA"]
cli = os.environ["TUMORVIS_CLI"]
os.makedirs(data, exist_ok=True)
for name, seed in [("sample-study", 0), ("patient-1", 1), ("patient-2", 2), ("patient-3", 3)]:
    folder = os.path.join(data, name)
    if os.path.exists(os.path.join(folder, "study.json")) and os.path.exists(os.path.join(folder, "truth.json")):
        continue
    subprocess.run([cli, "sample-data", folder, "--seed", str(seed)], check=True, stdout=subprocess.DEVNULL)
# A study whose manifest lacks its time points: the cohort must report it and go on.
broken = os.path.join(data, "broken-study")
os.makedirs(broken, exist_ok=True)
with open(os.path.join(broken, "study.json"), "w") as f:
    json.dump({"format": "tumorvis-sample-study", "version": 1}, f)
print("test data in", data)
sys.exit(0)
