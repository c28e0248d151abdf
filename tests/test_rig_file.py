"""The rig file: the examples load, a file round-trips, and every error names file, line, key."""

from __future__ import annotations

from pathlib import Path

import pytest

import nhm_sym
from nhm_sym.params import Parameters
from nhm_sym.rig import (
    INTERVAL_STDS,
    PARAM_KEYS,
    RigFileError,
    dump_rig,
    load_rig,
    param_key,
    parse_rig,
)

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def test_paper_rig_is_table_ii_and_the_rig_preset() -> None:
    rig = nhm_sym.load_rig(EXAMPLES / "paper_rig.toml")
    assert rig.params == Parameters()
    scenario = rig.scenario(1.0)
    preset = nhm_sym.sim.SCENARIOS["rig"]
    names = (
        "control_rate",
        "delay_samples",
        "position_noise",
        "position_resolution",
        "pressure_noise",
        "pressure_resolution",
        "velocity_sensors",
        "valve_bandwidth",
        "valve_damping",
    )
    for name in names:
        assert getattr(scenario, name) == getattr(preset, name), name
    assert len(rig.digest) == 64 and rig.source is not None


def test_compact_rig_sets_what_it_says_and_leaves_the_rest_nominal() -> None:
    rig = load_rig(EXAMPLES / "compact_rig.toml")
    p = rig.params
    assert (p.A1, p.m, p.ps, p.f_v, p.zeta_v, p.xv_max) == (8e-4, 4.0, 1.2e7, 30.0, 0.8, 8e-4)
    nominal = Parameters()
    assert (p.k1, p.rho, p.sigma0) == (nominal.k1, nominal.rho, nominal.sigma0)
    # a range becomes the law's interval as it is
    assert p.C1_range == (20.0, 40.0)
    assert rig.sensor_sigma("pressure") == pytest.approx((3e4**2 + 1e3**2 / 12) ** 0.5)


def test_std_becomes_the_interval_at_two_sigma() -> None:
    rig = parse_rig(b"[parameters]\nC1_N = 50.0\n[uncertainty]\nC1_N = { std = 4.0 }\n")
    assert rig.params.C1_range == (50.0 - INTERVAL_STDS * 4.0, 50.0 + INTERVAL_STDS * 4.0)


def test_a_value_without_uncertainty_moves_the_law_s_interval_with_it() -> None:
    """Friction and leakage set without an [uncertainty]: the law's interval is Table II's
    moved with the value, the same relative width (+-20 % friction, +-50 % leakage), so the
    law's nominal value (the midpoint) is the file's; one not set stays Table II's."""
    rig = parse_rig(b"[parameters]\nC1_N = 30.0\nc2_m3_per_s_Pa = 1.5e-11\n")
    p, table_ii = rig.params, Parameters()
    assert p.C1_range == pytest.approx((24.0, 36.0)) and p.C01 == pytest.approx(30.0)
    assert p.c2_range == pytest.approx((0.75e-11, 2.25e-11)) and p.c02 == pytest.approx(1.5e-11)
    assert (p.C2_range, p.c1_range) == (table_ii.C2_range, table_ii.c1_range)
    # set again in Python: the interval moves from where the rig had it
    again = rig.with_params({"C1": 45.0}).params
    assert again.C1_range == pytest.approx((36.0, 54.0)) and again.C01 == pytest.approx(45.0)
    # an uncertainty given is the interval, whatever the value
    ranged = parse_rig(
        b"[parameters]\nC1_N = 30.0\n[uncertainty]\nC1_N = { range = [20.0, 50.0] }\n"
    )
    assert ranged.params.C1_range == (20.0, 50.0)


def test_a_param_flag_moves_the_law_s_interval_with_it() -> None:
    """``--param C1=30`` without a rig file: the law's nominal friction is 30 N, not Table
    II's 50 N (the flag's value reaches the law and the plant together)."""
    import argparse

    from nhm_sym.reporting import scenario_args

    rig, params = scenario_args.rig_options(argparse.Namespace(rig=None, param=["C1=30"]))
    assert rig is None
    assert params.C1 == 30.0 and params.C01 == pytest.approx(30.0)
    assert params.replace(C1=50.0, C1_range=Parameters().C1_range) == Parameters()


@pytest.mark.parametrize("name", ["compact_rig.toml", "paper_rig.toml"])
def test_dump_reads_back_the_same_rig(name: str) -> None:
    rig = load_rig(EXAMPLES / name)
    back = parse_rig(dump_rig(rig, ["a comment"]).encode())
    for field in ("params", "offsets", "uncertainty", "unknown", "rate_Hz", "delay_samples",
                  "position_noise_m", "pressure_resolution_Pa", "velocity_sensors", "plant",
                  "name"):  # fmt: skip
        assert getattr(back, field) == getattr(rig, field), field


def test_every_parameter_key_carries_its_unit() -> None:
    assert param_key("beta") == "beta_Pa" and param_key("c1") == "c1_m3_per_s_Pa"
    assert param_key("phi1") == "phi1"  # dimensionless: no suffix
    assert set(PARAM_KEYS) >= {"m_kg", "A1_m2", "ps_Pa", "C1_N", "D1_N_s_per_m"}


BAD: list[tuple[bytes, str]] = [
    (b"[rig]\nname = 'x'\n\n[parameters]\nbeta = 1e9\n", "f.toml:5: [parameters] beta: unknown"),
    (b"[parameters]\nf_v_Hz = 30.0\n", "set it as [valve] bandwidth_Hz"),
    (b"[valve]\n# c\ndamping = -1\n", "f.toml:3: [valve] damping: = -1 must be > 0"),
    (b"[parameters]\nphi1 = 2.0\n", "f.toml:2: [parameters] phi1: parameter 'phi1' = 2.0"),
    (b"[sensors]\nposition_noise_m = 'x'\n", "f.toml:2: [sensors] position_noise_m: = 'x' must"),
    (b"[rig]\nplant = 'foo'\n", "f.toml:2: [rig] plant: = 'foo' is not one of"),
    (b"[sampling]\ndelay_samples = 1.5\n", "f.toml:2: [sampling] delay_samples: = 1.5 must be an"),
    (b"[uncertainty]\nbeta_Pa = { std = -1 }\n", "f.toml:2: [uncertainty.beta_Pa] std: = -1"),
    (b"[uncertainty]\nC1_N = { range = [60, 40] }\n", "f.toml:2: [uncertainty.C1_N] range"),
    (b"[uncertainty]\nC1_N = { range = [60, 70] }\n", "does not contain the rig's value 50.0"),
    (b"[uncertainty]\nbeta = { std = 1 }\n", "f.toml:2: [uncertainty] beta: is not a quantity"),
    (b"[identify]\nunknown = ['beta']\n", "f.toml:2: [identify] unknown: entry 0 = 'beta'"),
    (b"[nonsense]\nx = 1\n", "f.toml:1: [nonsense]: unknown table"),
    (b"[parameters\n", "f.toml: not valid TOML"),
]  # fmt: skip


@pytest.mark.parametrize(("text", "message"), BAD, ids=[m[:40] for _, m in BAD])
def test_a_bad_file_names_file_line_key_and_value(text: bytes, message: str) -> None:
    with pytest.raises(RigFileError) as info:
        parse_rig(text, "f.toml")
    assert message in str(info.value)


def test_a_missing_file_is_named(tmp_path: Path) -> None:
    with pytest.raises(RigFileError, match="nope.toml: cannot read"):
        load_rig(tmp_path / "nope.toml")


@pytest.mark.parametrize(("gain", "where"), [("ps=100e5", "[parameters] ps_Pa"),
                                             ("f_v=60", "[valve] bandwidth_Hz"),
                                             ("C01=40", "[uncertainty] of C1")])  # fmt: skip
def test_gain_refuses_a_physical_parameter(gain: str, where: str,
                                           capsys: pytest.CaptureFixture) -> None:  # fmt: skip
    from nhm_sym.cli import main

    assert main(["simulate", "--design", "ours_reduced", "--gain", gain, "--t-end", "0.1"]) == 2
    err = capsys.readouterr().err
    assert "is a physical parameter, not a design constant" in err and where in err


OFF_PRESET_RIG = b"""[valve]
bandwidth_Hz = 45.0
damping = 0.6
stroke_m = 9.0e-4

[sampling]
rate_Hz = 500.0
delay_samples = 3

[sensors]
position_noise_m = 3.0e-6
position_resolution_m = 2.0e-6
pressure_noise_Pa = 4.0e4
pressure_resolution_Pa = 2.0e3
velocity_sensors = true
"""
"""A rig file whose every sampling, sensor and valve value differs from the rig preset's."""


def test_every_sampling_sensor_and_valve_value_reaches_the_loop() -> None:
    from nhm_sym.sim import SCENARIOS

    preset = SCENARIOS["rig"]
    scenario = parse_rig(OFF_PRESET_RIG).over(preset)
    expected = {  # the file's values as typed above, by the Scenario field each sets
        "valve_bandwidth": 45.0, "valve_damping": 0.6, "spool_limit": 9.0e-4,
        "control_rate": 500.0, "delay_samples": 3,
        "position_noise": 3.0e-6, "position_resolution": 2.0e-6,
        "pressure_noise": 4.0e4, "pressure_resolution": 2.0e3, "velocity_sensors": True,
    }  # fmt: skip
    for field, value in expected.items():
        assert getattr(preset, field) != value, f"the preset already has {field} = {value}"
        assert getattr(scenario, field) == value, field
    # what stays the scenario's (a rig file does not say how long a run is)
    assert (scenario.t_end, scenario.seed) == (preset.t_end, preset.seed)
