"""The tests' process and the command-line runs it starts: torch on one thread (the tests'
tensors are small, and a second thread costs more in handing over than it computes: the
suite takes about half the time on one), unless OMP_NUM_THREADS says otherwise; kmfbench
first, as it sets MKL's reproducibility mode before torch's first computation."""

import os

os.environ.setdefault("OMP_NUM_THREADS", "1")  # read when torch starts; child processes inherit it
# the user's robot folder (platformdirs: XDG_DATA_HOME on Linux) in a fresh folder, so that no
# test reads or writes the real one
if "KMFBENCH_TEST_DATA_HOME" not in os.environ:
    import tempfile

    os.environ["KMFBENCH_TEST_DATA_HOME"] = tempfile.mkdtemp(prefix="kmfbench-data-")
os.environ["XDG_DATA_HOME"] = os.environ["KMFBENCH_TEST_DATA_HOME"]

import kmfbench  # noqa: E402, F401
