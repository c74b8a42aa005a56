#!/usr/bin/env bash
# Builds the package if needed and runs the whole test suite (gtests and rostests through catkin's
# run_tests). Exits non-zero on any failure (catkin_test_results).
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/env.sh"
bash "$IBMFEM_SRC/scripts/install_deps.sh"
bash "$IBMFEM_SRC/scripts/build.sh"
# The rostests are local: if this machine's name still does not resolve, let ROS announce localhost.
getent hosts "$(hostname)" >/dev/null 2>&1 || export ROS_HOSTNAME=localhost
rm -rf "$IBMFEM_WS/build/test_results"
catkin_make -C "$IBMFEM_WS" -j"${IBMFEM_JOBS:-$(nproc)}" run_tests
set +e
summary=$(catkin_test_results "$IBMFEM_WS/build/test_results" --verbose 2>&1); rc=$?
set -e
echo "$summary" | grep -vE '^\s*$' | tail -40
# One plain closing line: "N passed, N failed".
python3 - "$IBMFEM_WS/build/test_results" <<'PY'
import sys, glob, xml.etree.ElementTree as ET
tests = failed = skipped = 0
for f in glob.glob(sys.argv[1] + "/**/*.xml", recursive=True):
    try:
        r = ET.parse(f).getroot()
    except ET.ParseError:
        failed += 1; continue
    suites = [r] if r.tag == "testsuite" else r.findall("testsuite")
    for s in suites:
        tests += int(s.get("tests", 0)); skipped += int(s.get("skipped", s.get("disabled", 0)) or 0)
        failed += int(s.get("failures", 0)) + int(s.get("errors", 0))
print(f"tests: {tests - failed - skipped} passed, {failed} failed, {skipped} skipped")
PY
exit $rc
