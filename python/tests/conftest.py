import os
import sys

import pytest

# A source checkout without PYTHONPATH: use the build's copy of the package.
_build = os.path.join(os.path.dirname(__file__), "..", "..", "build", "python")
if "undertow" not in sys.modules and os.path.isdir(_build) and not os.environ.get("PYTHONPATH"):
    sys.path.insert(0, os.path.abspath(_build))


@pytest.fixture(scope="session")
def source_dir():
    return os.environ.get("UNDERTOW_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))

import warnings  # noqa: E402

# Debian's netCDF4 was built against an older numpy header; the two agree on
# everything this package uses.
warnings.filterwarnings("ignore", message="numpy.ndarray size changed")
