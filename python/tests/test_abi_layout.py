"""cffi's reading of env.h against the C compiler's layout of the same
structs (tests/abi/struct_layout.c), field by field."""

import json
import os
import subprocess

import pytest

from undertow._abi import ffi


@pytest.fixture(scope="module")
def c_layout():
    exe = os.environ.get("UNDERTOW_STRUCT_LAYOUT")
    if not exe:
        pytest.fail("UNDERTOW_STRUCT_LAYOUT names the abi_struct_layout program (ctest sets it)")
    return json.loads(subprocess.run([exe], check=True, capture_output=True, text=True).stdout)


@pytest.mark.parametrize(
    "struct", ["env_loader_info", "env_plugin_info", "env_host_callbacks", "env_body_state", "env_wave_condition"]
)
def test_struct_layout_matches_the_c_compiler(c_layout, struct):
    ours = ffi.typeof(struct)
    theirs = c_layout[struct]
    assert ffi.sizeof(ours) == theirs["size"]
    fields = {name: (f.offset, ffi.sizeof(f.type)) for name, f in ours.fields}
    assert fields == {name: tuple(v) for name, v in theirs["fields"].items()}


def test_every_struct_of_env_h_is_checked(c_layout):
    import re

    from undertow._abi import INCLUDE_DIR

    with open(os.path.join(INCLUDE_DIR, "undertow", "env.h"), encoding="utf-8") as f:
        declared = set(re.findall(r"typedef struct (\w+) \{", f.read()))
    assert declared == set(c_layout)
