"""Parameter validation: messages name the key and the allowed range; YAML round trip."""
import pytest

from woundheal import ParamError, Params, load_params


def test_defaults_are_table_1():
    p = Params(reading="literal").resolved()
    assert (p.K, p.A0, p.P0, p.Gamma, p.f_p, p.v0, p.D_r) == (0.2, 100.0, 36.0, 20.0, 2.0, 10.0, 5.0)
    assert (p.rho, p.E_s, p.mu, p.h_s, p.k_f, p.k_off, p.k_on) == (0.6, 4.0, 7.2e4, 5.0, 4e5, 25.0, 500.0)
    assert (p.R, p.AR, p.gamma_ps, p.k_p, p.dt, p.N) == (15.0, 1.0, 300.0, 4.0, 3.6, 150)
    ip = p.internal()
    assert ip["mu"] == pytest.approx(20.0)          # nN hr/um (A01)
    assert ip["k_s"] == pytest.approx(17.32, rel=1e-3)
    assert ip["a"] == pytest.approx(1.387, rel=1e-3)
    assert p.gamma == -1440.0 and p.p0 == pytest.approx(3.6)
    assert 3 * 1e-1 * 1e5 * 1e-2 == pytest.approx(300.0)  # C12: 3 pN x 1e5 motors = 300 nN


@pytest.mark.parametrize("key,value,fragment", [
    ("E_s", -1.0, "E_s"), ("k_p", 1e9, "[0.0, 1000000.0]"), ("substrate", "jelly", "elastic"),
    ("N", 2.5, "integer"), ("t1", "maybe", "true or false"),
])
def test_bad_values_name_key_and_range(key, value, fragment):
    with pytest.raises(ParamError) as e:
        Params().replace(**{key: value})
    assert key in str(e.value) and fragment in str(e.value)


def test_unknown_key_suggests_the_right_one():
    with pytest.raises(ParamError, match="did you mean k_p"):
        load_params(None, ["kp=3"])


def test_yaml_round_trip(tmp_path):
    p = Params(k_p=1000.0, E_s=16.0, shape="flower", t1=False)
    f = tmp_path / "p.yaml"
    p.to_yaml(f)
    assert Params.from_yaml(f) == p
    assert load_params(str(f), ["E_s=0.5"]).E_s == 0.5
    assert p.differences() == {"k_p": 1000.0, "E_s": 16.0, "shape": "flower", "t1": False}


def test_set_strings_are_coerced():
    p = load_params(None, ["N=200", "t1=false", "k_p=16", "integrator=explicit"])
    assert p.N == 200 and p.t1 is False and p.k_p == 16.0 and p.integrator == "explicit"


def test_named_f_p_values():
    from woundheal.model.params import F_P_CALIBRATE

    assert load_params(None, ["f_p=calibrated"]).f_p == F_P_CALIBRATE
    assert load_params(None, ["f_p=paper"]).f_p == 2.0
    assert load_params(None, ["reading=literal"]).resolved().f_p == 2.0
    assert Params().f_p is None  # the reading's choice: calibrated by C03 (docs/model.md)
