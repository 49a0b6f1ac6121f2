import os
import sys

# A source checkout without PYTHONPATH: use the build's copy of the package.
_build = os.path.join(os.path.dirname(__file__), "..", "..", "build", "python")
if "undertow" not in sys.modules and os.path.isdir(_build) and not os.environ.get("PYTHONPATH"):
    sys.path.insert(0, os.path.abspath(_build))
