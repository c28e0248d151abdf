"""``nhm_sym.Controller``: the generated stateful C controller of a design, from Python.

The C (``generated/c/nhm_<design>_controller.c`` and the law it calls) is compiled on
first use with the system compiler into a shared library, cached under a hash of its
sources, the compiler and the flags (:mod:`nhm_sym.controller_library`), and called through
ctypes. The struct is allocated by Python and its members are exposed as read-only numpy
views, so what Python reads is what the C holds::

    ctl = Controller("ours_reduced", dt=5e-4)
    u = ctl.step(y, setpoint=0.01)      # y: the law's state vector
    ctl.state.estimates, ctl.state.reference

A step the C refuses (a non-finite or out-of-domain measurement) raises
:class:`MeasurementError` naming the element and its value; the C has then left its
state untouched and written the safe command, which the error carries (``command``).
"""

from __future__ import annotations

import ctypes
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import checked, equilibrium, generated, manifest
from .controller_library import (
    BUILD_FLAGS,
    PRECISIONS,
    build_library,
    cache_dir,
    controller_law,
    controller_prefix,
    controllers,
    hoisted_count,
    struct_fields,
)
from .errors import DomainError, GenerationError, NhmError, ParameterError, ShapeError
from .params import Parameters
from .rig import Rig
from .rig_gains import RigLimits
from .sim.gain_rules import limited_gains

__all__ = [
    "DEFAULT_RATE",
    "BUILD_FLAGS",
    "Controller",
    "ControllerState",
    "MeasurementError",
    "build_library",
    "cache_dir",
    "controllers",
    "default_start",
    "struct_fields",
]

DEFAULT_RATE = 20.0
"""rad/s, ``a`` of the reference filter: the paper's step (``nhm_sym.experiments.STEP``)."""

SAMPLE_PERIOD_REL = 1e-9
"""How far ``dt`` may be from a rig's ``1/rate_Hz``, relative: the rounding of a period
written as a decimal, nothing a different rate could hide in."""

STATUS_NAMES: Mapping[int, str] = {
    0: "NHM_OK",
    1: "NHM_ERR_NONFINITE_INPUT",
    2: "NHM_ERR_DOMAIN",
    3: "NHM_ERR_NONFINITE_OUTPUT",
    4: "NHM_ERR_PARAM",
}
"""The status codes of ``nhm_common.h``."""


class MeasurementError(DomainError):
    """A step the C refused: ``status`` is its code, ``command`` the safe command it wrote.

    The controller's state is as it was before the step.
    """

    def __init__(self, message: str, status: int, command: np.ndarray) -> None:
        super().__init__(message)
        self.status = status
        self.command = command


@dataclass(frozen=True)
class ControllerState:
    """Read-only numpy views of the C struct: they follow every step."""

    reference: np.ndarray
    """``r, r', ..., r^(n)`` at the current sample (m, m/s, ...)."""
    estimates: np.ndarray
    """The adaptive estimates, in the law's ``dhat`` order."""
    command: np.ndarray
    """m, the last command a successful step wrote."""
    lower: np.ndarray
    upper: np.ndarray
    transition: np.ndarray
    """The reference filter's transition over ``dt`` (n+1 x n+1)."""
    params: np.ndarray
    """The validated parameter vector of the law (the hoisted struct's ``p``)."""
    constants: np.ndarray
    """The law's parameter-only subexpressions its ``_hoist`` computed (the struct's ``c``)."""


def _view(field: Any, shape: tuple[int, ...] | None = None) -> np.ndarray:
    arr = np.ctypeslib.as_array(field)
    if shape is not None:
        arr = arr.reshape(shape)
    arr.flags.writeable = False
    return arr


def default_start(design: str, params: Parameters | None = None,
                  gains: Mapping[str, float] | None = None) -> np.ndarray:  # fmt: skip
    """The law's state where the simulator starts ``design``: the hold at 0 (the preloaded
    hold for a law with an internal preload ``Fpre``, the emitted one unless ``gains`` sets
    it), on the law's own plant."""
    info = manifest.function_info(controller_law(design))
    d = manifest.designs()[design]
    functions = [manifest.plants()[p] for p in d.plants]
    states = info.inputs[0].elements
    fits = [f for f in functions if manifest.function_info(f).inputs[0].elements == states]
    if not fits:
        raise GenerationError(f"{d.controller}: no plant of design {design!r} has its state vector")
    defaults = dict(zip(info.params.elements, info.defaults, strict=True))
    defaults.update(gains or {})
    preload = defaults[d.preload] if d.preload is not None else 0.0
    hold = equilibrium.hold_equilibrium(fits[0], params or Parameters(), 0.0, preload=preload)
    return np.array(hold.x, dtype=float)


class Controller:
    """The stateful C controller of ``design`` (``"ours"``, ``"ours_reduced"``, ``"paper"``,
    ``"paper_reduced"``), sampled every ``dt`` seconds.

    Parameters
    ----------
    design : str
        A key of :func:`controllers`.
    dt : float
        s, the sample period, > 0.
    params : Parameters, optional
        Nominal plant parameters for the law's ``p`` (default Table II).
    gains : mapping, optional
        Design constants by name; the rest keep the emitted defaults, or for a design with
        a gain rule (our rig designs), the rule's for ``rig``.
    rig : RigLimits or Rig, optional
        The rig a design with a gain rule is sized for (:mod:`nhm_sym.rig_gains`); default
        this ``dt``, one sample of delay and the valve of ``params`` (``f_v``, ``zeta_v``).
        A :class:`~nhm_sym.rig.Rig` (:func:`nhm_sym.load_rig`) gives its rate, delay and
        valve, its physical parameters as ``params`` (so not with them; ``dt`` must be its
        sample period) and its internal preload under ``gains``: the law of that rig's bundle.
    rate : float
        rad/s, ``a`` of the reference filter ``(a/(s+a))^(n+1)``.
    y0 : sequence, optional
        The measurement the controller starts at rest at (the law's state vector);
        default :func:`default_start`.
    precision : {"double", "float"}
        The C ``real``.
    compiler, build_dir
        The C compiler and where the built library is cached (default :func:`cache_dir`).

    Raises
    ------
    ParameterError, DomainError, ShapeError
        Naming the element and its value, for a bad ``dt``, ``rate``, parameter or ``y0``.
    """

    def __init__(
        self,
        design: str,
        dt: float,
        params: Parameters | None = None,
        *,
        gains: Mapping[str, float] | None = None,
        rig: RigLimits | Rig | None = None,
        rate: float = DEFAULT_RATE,
        y0: Sequence[float] | np.ndarray | None = None,
        precision: str = "double",
        compiler: str = "cc",
        build_dir: Path | None = None,
    ) -> None:
        self.design = design
        self.law = controller_law(design)
        self.prefix = controller_prefix(design)
        self.precision = precision
        for name, value in (("dt", dt), ("rate", rate)):
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParameterError(f"{self.prefix}: {name} = {value!r} must be a real number")
            if not (np.isfinite(value) and value > 0):
                raise ParameterError(f"{self.prefix}: {name} = {value!r} must be finite and > 0")
        self.dt, self.rate = float(dt), float(rate)
        if isinstance(rig, Rig):
            params, gains, rig = self._on_rig(rig, params, gains)
        self._params = params
        self.info = manifest.function_info(self.law)
        nominal = params or Parameters()
        valve = {"valve_bandwidth": nominal.f_v, "valve_damping": nominal.zeta_v}
        limits = rig or RigLimits(sample_rate=1.0 / self.dt, delay=1, **valve)
        gains = limited_gains(manifest.designs()[design], limits, nominal, gains)
        self.p = manifest.param_vector(self.info, nominal, gains)
        checked.check_params(self.law, self.info.params.elements, self.p,
                             generated.entry(self.law)["source"])  # fmt: skip
        if precision not in PRECISIONS:
            raise ParameterError(f"precision = {precision!r} must be one of {list(PRECISIONS)}")
        creal, self.dtype, _ = PRECISIONS[precision]
        path = build_library(design, precision, compiler=compiler, directory=build_dir)
        self._lib = ctypes.CDLL(str(path))
        self._bind(creal)
        start = default_start(design, params, gains) if y0 is None else y0
        y = self._measurement(start, "y0")
        p, y_real = self._real(self.p), self._real(y)
        status = self._init(ctypes.byref(self._struct), self._ptr(p), creal(self.dt),
                            creal(self.rate), self._ptr(y_real))  # fmt: skip
        if status != 0:
            raise self._diagnose(status, y, "init")

    def _on_rig(self, rig: Rig, params: Parameters | None, gains: Mapping[str, float] | None,
                ) -> tuple[Parameters, dict[str, float], RigLimits]:  # fmt: skip
        """The law's parameters, gains and limits on ``rig``; refuses what contradicts it."""
        if params is not None:
            raise ParameterError(f"{self.prefix}: give rig or params, not both: the rig's "
                                 "parameters are the law's")  # fmt: skip
        period = 1.0 / rig.rate_Hz
        if abs(self.dt - period) > SAMPLE_PERIOD_REL * period:
            raise ParameterError(f"{self.prefix}: dt = {self.dt!r} s is not the rig's sample "
                                 f"period 1/{rig.rate_Hz:g} Hz = {period!r} s")  # fmt: skip
        p = rig.params
        limits = RigLimits(rig.rate_Hz, rig.delay_samples, p.f_v, p.zeta_v)
        return p, {**rig.preload_gains(self.design), **dict(gains or {})}, limits

    def _bind(self, creal: Any) -> None:
        size = getattr(self._lib, f"{self.prefix}_size")
        size.restype, size.argtypes = ctypes.c_size_t, []
        fields = struct_fields(self.design, creal, hoisted_count(self.design, creal, size()))
        self._type = type(f"{self.prefix}_t", (ctypes.Structure,), {"_fields_": fields})
        if size() != ctypes.sizeof(self._type):
            raise GenerationError(
                f"{self.prefix}_t is {size()} bytes in C, {ctypes.sizeof(self._type)} here: "
                "the struct layout changed, regenerate and update struct_fields"
            )
        self._struct = self._type()
        ptr: Any = ctypes.POINTER(self._type)
        arr: Any = ctypes.POINTER(creal)
        self._init = getattr(self._lib, f"{self.prefix}_init")
        self._init.argtypes = [ptr, arr, creal, creal, arr]
        self._reset = getattr(self._lib, f"{self.prefix}_reset")
        self._reset.argtypes = [ptr, arr]
        self._step = getattr(self._lib, f"{self.prefix}_step")
        self._step.argtypes = [ptr, arr, creal, arr]
        for f in (self._init, self._reset, self._step):
            f.restype = ctypes.c_int
        self._creal = creal
        self._u = np.zeros(self.info.output("u").size, dtype=self.dtype)

    def _real(self, values: np.ndarray) -> np.ndarray:
        return np.ascontiguousarray(values, dtype=self.dtype)

    def _ptr(self, arr: np.ndarray) -> Any:
        # the caller keeps arr alive over the call
        return arr.ctypes.data_as(ctypes.POINTER(self._creal))

    def _measurement(self, y: Any, what: str) -> np.ndarray:
        port = self.info.inputs[0]
        try:
            arr = np.asarray(y, dtype=float).reshape(-1)
        except (TypeError, ValueError) as err:
            raise ShapeError(f"{self.prefix}: {what} is not an array of numbers: {err}") from None
        if arr.shape != (port.size,):
            raise ShapeError(
                f"{self.prefix}: {what} must have {port.size} elements ({', '.join(port.elements)})"
                f", got shape {np.shape(y)}"
            )
        return arr

    def _diagnose(self, status: int, y: np.ndarray, call: str) -> NhmError:
        """The C's refusal as an error naming the element, through the law's own checks."""
        name = STATUS_NAMES.get(status, str(status))
        what = f"{self.prefix}_{call}: {name}"
        try:
            ref = np.zeros(self.info.input("r").size)  # r has no domain: its value cannot matter
            dhat = np.zeros(self.info.input("dhat").size) if call == "init" else self.estimates
            state = self.state.reference if call != "init" else ref
            checked.check_inputs(self.law, [y, state, dhat, self.p])
        except NhmError as err:
            what = f"{what}: {err}"
        else:
            try:
                checked.evaluate(self.law, y, state, dhat, self.p)
            except NhmError:
                what = f"{what}: the law overflowed at these inputs"
            else:  # in double; a float law may also overflow where the double one does not
                what = (
                    f"{what}: the update overflowed (the advanced reference or an estimate "
                    f"is not finite in {self.precision}; the law is finite here in double)"
                )
        if call == "step":
            return MeasurementError(what + "; state unchanged, safe command written", status,
                                    self._u.copy())  # fmt: skip
        return ParameterError(what) if status == 4 else DomainError(what)

    @property
    def estimates(self) -> np.ndarray:
        return _view(self._struct.dhat)

    @property
    def state(self) -> ControllerState:
        """Read-only views of the C struct (they change with each step)."""
        n = self.info.input("r").size
        s = self._struct
        return ControllerState(
            reference=_view(s.ref), estimates=_view(s.dhat), command=_view(s.u),
            lower=_view(s.lower), upper=_view(s.upper), transition=_view(s.phi, (n, n)),
            params=_view(s.p), constants=_view(s.c),
        )  # fmt: skip

    def raw(self) -> bytes:
        """The struct's bytes, e.g. to show a refused step left them as they were."""
        return ctypes.string_at(ctypes.addressof(self._struct), ctypes.sizeof(self._struct))

    def step(self, y: Sequence[float] | np.ndarray, setpoint: float) -> np.ndarray:
        """One sample: the spool commands (m) for measurement ``y`` and ``setpoint`` (m).

        Raises
        ------
        ShapeError
            If ``y`` is not the law's state vector.
        MeasurementError
            If the C refused the sample (its status), naming the element and value.
        """
        arr = self._measurement(y, "y")
        if isinstance(setpoint, bool) or not isinstance(setpoint, (int, float, np.floating)):
            raise ShapeError(f"{self.prefix}: setpoint = {setpoint!r} must be a real number")
        y_real = self._real(arr)
        status = self._step(ctypes.byref(self._struct), self._ptr(y_real),
                            self._creal(float(setpoint)), self._ptr(self._u))  # fmt: skip
        if status != 0:
            if not np.isfinite(setpoint):
                raise MeasurementError(
                    f"{self.prefix}_step: NHM_ERR_NONFINITE_INPUT: setpoint = {setpoint!r} is not "
                    "finite; state unchanged, safe command written", status, self._u.copy(),
                )  # fmt: skip
            raise self._diagnose(status, arr, "step")
        return self._u.copy()

    def reset(self, y0: Sequence[float] | np.ndarray | None = None) -> None:
        """Back to rest at ``y0`` (default :func:`default_start`), keeping p, dt and rate."""
        start = default_start(self.design, self._params) if y0 is None else y0
        y = self._measurement(start, "y0")
        y_real = self._real(y)
        status = self._reset(ctypes.byref(self._struct), self._ptr(y_real))
        if status != 0:
            raise self._diagnose(status, y, "reset")
