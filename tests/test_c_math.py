"""The math helpers of ``nhm_common.h`` against long-double references, in double and float.

``nhm_sech2`` and ``nhm_tanh_sech2`` replace ``1 - tanh(a)^2`` (which cancels once tanh
saturates) in every generated law; they are checked here on their own, over a dense
grid, so an error in them cannot hide behind a law's other terms.
"""

from __future__ import annotations

import ctypes
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

GENERATED_C = Path(__file__).resolve().parents[1] / "generated" / "c"
ULP_TOL = {"double": 8.0, "float": 8.0}
"""Relative error in units of the format's epsilon: the helpers were measured at 4.2 ulp
(double) and 4.0 ulp (float) worst over 2e6 points; 8 leaves room for libm differences."""
TINY = {"double": 1e-300, "float": 1e-36}
"""Absolute error allowed where sech^2 is below the smallest normal (past NHM_SECH2_CUT the
helpers return 0): the true value there is under 5e-308 (double), 6e-38 (float)."""
EPS = {"double": float(np.finfo(np.float64).eps), "float": float(np.finfo(np.float32).eps)}

_SOURCE = """
#include "nhm_common.h"
void eval(const real *a, int n, real *t, real *s, real *s_alone) {
    for (int i = 0; i < n; i++) {
        nhm_tanh_sech2_pair p = nhm_tanh_sech2(a[i]);
        t[i] = p.t;
        s[i] = p.s;
        s_alone[i] = nhm_sech2(a[i]);
    }
}
"""


@pytest.fixture(scope="module", params=["double", "float"])
def helpers(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory):
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler (cc) on PATH")
    precision = request.param
    d = tmp_path_factory.mktemp(f"math_{precision}")
    (d / "m.c").write_text(_SOURCE)
    flags = ["-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O2", "-fPIC", "-shared"]
    if precision == "float":
        flags.append("-DNHM_REAL_FLOAT")
    lib = d / "m.so"
    subprocess.run([cc, *flags, "-I", str(GENERATED_C), str(d / "m.c"), "-o", str(lib), "-lm"],
                   check=True)  # fmt: skip
    dtype = np.float64 if precision == "double" else np.float32
    fn = ctypes.CDLL(str(lib)).eval

    def call(a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        a = np.ascontiguousarray(a, dtype=dtype)
        outs = [np.empty_like(a) for _ in range(3)]
        ptr = ctypes.POINTER(ctypes.c_double if precision == "double" else ctypes.c_float)
        fn(a.ctypes.data_as(ptr), ctypes.c_int(len(a)), *(o.ctypes.data_as(ptr) for o in outs))
        return outs[0], outs[1], outs[2]

    return precision, dtype, call


def _grid(dtype: type) -> np.ndarray:
    rng = np.random.default_rng(20261213)
    mags = np.concatenate([
        rng.uniform(0, 4, 100_000),
        10 ** rng.uniform(-8, np.log10(400.0), 100_000),
        [0.0, 0.55, 0.549999, 0.550001, 9.0, 19.0, 43.0, 354.0, 355.0],
    ])  # fmt: skip
    mags = np.append(mags, np.finfo(dtype).max)
    return np.concatenate([mags, -mags]).astype(dtype)


def test_tanh_and_sech2_match_long_double(helpers) -> None:
    precision, dtype, call = helpers
    a = _grid(dtype)
    t, s, s_alone = call(a)
    al = a.astype(np.longdouble)
    t_ref = np.tanh(al)
    with np.errstate(over="ignore"):
        s_ref = 1 / np.cosh(al) ** 2
    tol = ULP_TOL[precision] * EPS[precision]
    err_t = np.abs(t - t_ref) / np.maximum(np.abs(t_ref), np.finfo(dtype).tiny)
    assert float(np.max(err_t)) <= tol, a[np.argmax(err_t)]
    for got in (s, s_alone):
        err = np.abs(got - s_ref)
        normal = s_ref > np.finfo(dtype).tiny * 1e3
        rel = err[normal] / s_ref[normal]
        assert float(np.max(rel)) <= tol, a[normal][np.argmax(rel)]
        assert float(np.max(err[~normal])) <= TINY[precision]


def test_special_values(helpers) -> None:
    _, dtype, call = helpers
    a = np.array([np.nan, np.inf, -np.inf, 0.0, -0.0], dtype=dtype)
    t, s, s_alone = call(a)
    assert np.isnan(t[0]) and np.isnan(s[0]) and np.isnan(s_alone[0])
    assert (t[1], t[2], s[1], s[2]) == (1.0, -1.0, 0.0, 0.0)
    assert t[3] == 0.0 and s[3] == 1.0 and np.signbit(t[4])
