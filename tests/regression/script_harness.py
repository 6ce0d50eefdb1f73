"""The harness of the regression tests that run grip's scripts/ as a user runs them: a clean
work directory with a directory 'elsewhere' to run from (not the repository), commands with the
environment Open MPI needs as root and on 2 cores, one printed line per check and a summary.

    h = Harness(work_dir, timeout=300)
    r = h.sh([script, run_dir])          # subprocess.run in h.elsewhere, output captured
    h.check(r.returncode == 0, "what")   # 'ok:   what' or 'FAIL: what'
    h.finish()                           # 'N passed, M failed'; exit 1 on a failure
"""
import os
import shutil
import subprocess
import sys

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1")


class Harness:
    def __init__(self, work, timeout=300):
        self.work = os.path.abspath(work)
        shutil.rmtree(self.work, ignore_errors=True)
        self.elsewhere = os.path.join(self.work, "elsewhere")
        os.makedirs(self.elsewhere)
        self.timeout = timeout
        self.passed = self.failed = 0

    def check(self, ok, what):
        print(("ok:   " if ok else "FAIL: ") + what)
        self.passed += bool(ok)
        self.failed += not ok

    def sh(self, cmd, cwd=None):
        return subprocess.run(cmd, cwd=cwd or self.elsewhere, env=ENV, capture_output=True,
                              text=True, timeout=self.timeout)

    def finish(self):
        print(f"{self.passed} passed, {self.failed} failed")
        sys.exit(1 if self.failed else 0)
