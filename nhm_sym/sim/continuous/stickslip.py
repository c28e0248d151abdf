"""Coulomb friction's stick-slip, integrated as Filippov's sliding mode at ``v = 0``.

The Coulomb plants carry ``C_i sgn(v_i)`` (eq. (4)). Integrated as it stands, a piston
that comes to rest chatters across ``v_i = 0``: the friction flips by ``2 C_i`` at every
crossing, and the step-size control shrinks its steps to nothing (a run of 1 ms did not
finish in minutes). Filippov's solution of such a field is what happens physically:

- **slip**, ``v_i != 0``: the field as emitted;
- at ``v_i = 0`` with the accelerations on the two sides pointing at each other,
  ``a_i(0+) <= 0 <= a_i(0-)``, the piston **sticks**: the Filippov field's velocity row is
  0 and, since only that row depends on ``sgn(v_i)``, every other row is the emitted field
  at ``v_i = 0`` exactly (where ``sign(0) = 0``). The stuck velocity is frozen through the
  integration mask, so it stays exactly 0;
- it **breaks away** when the applied force exceeds the friction, ``a_i(0+) > 0`` or
  ``a_i(0-) < 0``: that guard crossing restarts the solver with the velocity just off 0 on
  the side it moves to.

``a_i(0+-)`` is the emitted field's velocity row at ``v_i = +-PROBE_SPEED``: no friction
parameter is read, so this holds for any Coulomb plant. It is the stick-slip model the
LuGre plants reach for stiff bristles and ``Fs = Fc`` (tests/test_stickslip.py compares the
two). Every switch restarts the solver at the switching time, found by bisection on the
step's dense output.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import casadi as ca
import numpy as np

from .assembly import Evaluator

__all__ = ["JUMP_MIN", "PROBE_SPEED", "SWITCH_XTOL", "StickSlip", "bisect_right"]

PROBE_SPEED = 1e-12
"""m/s. The velocity a side is probed at and a piston breaking away starts with: ``sgn`` is
already +-1 there, while viscous friction ``D v`` (100 N s/m) adds 1e-10 N, nothing against
50 N of Coulomb friction; it is 1e-4 of the velocities' absolute tolerance."""

JUMP_MIN = 1e-6
"""m/s^2. A velocity row whose value jumps by more than this across ``v = 0`` has Coulomb
friction (the jump is ``2 C_i / m_i``, about 17 m/s^2 at the defaults); a smooth row
differs by ``2 D_i PROBE_SPEED / m_i``, about 3e-11 m/s^2."""

SWITCH_XTOL = 1e-13
"""s. Width a switching time is bisected to: 1e-9 of the plant's fastest mode (~1e-4 s)."""

Guard = Callable[[float, np.ndarray], float]


def bisect_right(g: Callable[[float], float], a: float, b: float) -> float:
    """The right end of a bracket ``g(a) > 0 >= g(b)`` bisected to :data:`SWITCH_XTOL`.

    The right end, not the root: there the switch has certainly happened, so the mode
    decided at that point is the new one and the next segment does not start on the guard.
    """
    while b - a > SWITCH_XTOL:
        mid = 0.5 * (a + b)
        if mid <= a or mid >= b:
            break
        if g(mid) > 0:
            a = mid
        else:
            b = mid
    return b


class StickSlip:
    """The modes of every Coulomb velocity: ``0`` stuck, ``+1``/``-1`` slipping that way.

    ``rhs``: the closed loop's ``F(t, X, pp, pc, mask)``; ``velocities``: indices of the
    states with the role ``velocity``; ``names``: every integrated state.
    """

    def __init__(
        self,
        rhs: ca.Function,
        pp: np.ndarray,
        pc: np.ndarray,
        base_mask: np.ndarray,
        velocities: Sequence[int],
        names: Sequence[str],
        t0: float,
        x0: np.ndarray,
    ) -> None:
        self.probe = Evaluator(rhs, [pp, pc, np.ones(len(base_mask))])
        self.base_mask = np.asarray(base_mask, dtype=float)
        self.names = tuple(names)
        self.indices = tuple(
            i for i in velocities if self.base_mask[i] != 0 and self._jump(t0, x0, i) > JUMP_MIN
        )
        self.modes: dict[int, int] = {}

    def _sides(self, t: float, y: np.ndarray, i: int) -> tuple[float, float]:
        """``(a(0+), a(0-))``: the velocity row just above and just below ``v_i = 0``."""
        z = np.array(y, dtype=float)
        z[i] = PROBE_SPEED
        above = float(self.probe(t, z)[i])
        z[i] = -PROBE_SPEED
        below = float(self.probe(t, z)[i])
        return above, below

    def _jump(self, t: float, y: np.ndarray, i: int) -> float:
        above, below = self._sides(t, y, i)
        return below - above

    def _at_zero(self, t: float, y: np.ndarray, i: int) -> int:
        above, below = self._sides(t, y, i)
        if above > 0:
            return 1
        if below < 0:
            return -1
        return 0

    def start(self, t: float, y: np.ndarray) -> np.ndarray:
        """Decide every mode at the start; a velocity at 0 sticks or leaves on its side."""
        y = np.array(y, dtype=float)
        for i in self.indices:
            if y[i] != 0:
                self.modes[i] = int(np.sign(y[i]))
            else:
                self._set(y, i, self._at_zero(t, y, i))
        return y

    def _set(self, y: np.ndarray, i: int, mode: int) -> None:
        self.modes[i] = mode
        y[i] = mode * PROBE_SPEED

    def mask(self) -> np.ndarray:
        """The integration mask of the current modes: stuck velocities frozen."""
        m = self.base_mask.copy()
        for i, mode in self.modes.items():
            if mode == 0:
                m[i] = 0.0
        return m

    def guards(self) -> list[tuple[int, Guard]]:
        """``(index, g(t, y))`` per Coulomb velocity: ``g > 0`` while its mode holds."""
        out: list[tuple[int, Guard]] = []
        for i, mode in self.modes.items():
            if mode == 0:

                def g_stick(t: float, y: np.ndarray, i: int = i) -> float:
                    above, below = self._sides(t, y, i)
                    return min(-above, below)

                out.append((i, g_stick))
            else:

                def g_slip(t: float, y: np.ndarray, i: int = i, d: int = mode) -> float:
                    return float(d * y[i])

                out.append((i, g_slip))
        return out

    def switch(self, t: float, y: np.ndarray, i: int) -> np.ndarray:
        """The state after velocity ``i``'s guard fired at ``t``, its new mode set."""
        y = np.array(y, dtype=float)
        if self.modes[i] == 0:  # breaking away, on the side whose guard crossed
            above, below = self._sides(t, y, i)
            self._set(y, i, 1 if -above <= below else -1)
        else:  # came to rest: stick, or reverse
            y[i] = 0.0
            self._set(y, i, self._at_zero(t, y, i))
        return y

    def describe(self) -> str:
        """The modes in words, for a stop message."""
        word = {0: "stuck", 1: "slipping +", -1: "slipping -"}
        return ", ".join(f"{self.names[i]} {word[m]}" for i, m in self.modes.items())
