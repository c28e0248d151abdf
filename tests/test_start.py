"""Where a run starts (:func:`nhm_sym.sim.start.initial`): the controller's ``p`` it
returns is the one its preloaded hold was solved for."""

from __future__ import annotations

import numpy as np
import pytest

from nhm_sym.errors import ParameterError
from nhm_sym.experiments.distributions import draw, plant_parameters
from nhm_sym.manifest import designs, function_info, param_vector
from nhm_sym.params import Parameters
from nhm_sym.sim.start import initial


@pytest.mark.parametrize("gains", [None, {"Fpre": 30.0, "L7": 900.0}])
def test_a_preloading_law_starts_on_the_hold_of_the_p_it_is_given(
    gains: dict[str, float] | None,
) -> None:
    info = designs()["ours"]
    assert info.preload == "Fpre"
    pinfo, cinfo = function_info("nhm_plant_lugre"), function_info(info.controller)
    nominal, actual = Parameters(), plant_parameters(draw(2, 1)[0])
    x, pc, dhat = initial(pinfo, cinfo, actual, nominal, 0.0, None, None, None, gains,
                          info.bounds, info.preload)  # fmt: skip
    np.testing.assert_array_equal(pc, param_vector(cinfo, nominal, gains))
    defaults = dict(zip(cinfo.params.elements, cinfo.defaults, strict=True))
    fpre = (gains or {}).get("Fpre", defaults["Fpre"])
    state = dict(zip(pinfo.inputs[0].elements, x, strict=True))
    assert state["y1"] == pytest.approx(fpre / actual.k1, rel=1e-12)
    assert state["y2"] == pytest.approx(-fpre / actual.k2, rel=1e-12)
    np.testing.assert_array_equal(dhat, np.zeros(cinfo.input("dhat").size))


def test_unknown_gains_are_refused_before_the_hold_is_solved() -> None:
    """The preload's ``p`` is built first, so a bad gain is the error, not the hold (at
    0.5 m, past the stroke)."""
    info = designs()["ours"]
    pinfo, cinfo = function_info("nhm_plant_lugre"), function_info(info.controller)
    far = Parameters()
    with pytest.raises(ParameterError, match="unknown design constant"):  # 0.5 m: no hold
        initial(pinfo, cinfo, far, far, 0.5, None, None, None, {"nope": 1.0}, info.bounds,
                info.preload)  # fmt: skip
