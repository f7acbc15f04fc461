"""read_dma_csv: units, isotherm grouping and bad data (rotorlib/dma.py, notebook 17_your_material)."""
import csv

import numpy as np
import pytest

from rotorlib.dma import MAX_LOSS_FACTOR, example_path, group_isotherms, read_dma_csv


def _write(tmp_path, text, name="d.csv"):
    p = tmp_path / name
    p.write_text(text)
    return p


GOOD = """f,E_stor,E_loss,T
Hz,MPa,MPa,C
0.1,10,1,20.0
1,12,1.5,20.2
10,15,2,19.9
0.1,5,0.5,30.1
1,6,0.8,29.8
10,8,1.2,30.3
"""


def test_shipped_file_against_a_plain_csv_reading():
    """The DataFrame is the file's numbers in SI (read here with the csv module, independently)."""
    df = read_dma_csv(example_path())
    with open(example_path(), encoding="utf-8-sig") as fh:
        rows = list(csv.reader(fh))
    assert [c.strip() for c in rows[0]][:4] == ["f", "E_stor", "E_loss", "T"]
    data = np.array([[float(x) for x in r[:4]] for r in rows[2:]])
    assert len(df) == len(data) == 210
    assert np.allclose(df["frequency_hz"], data[:, 0], rtol=0, atol=0)
    assert np.allclose(df["storage_pa"], data[:, 1] * 1e6, rtol=1e-15)
    assert np.allclose(df["loss_pa"], data[:, 2] * 1e6, rtol=1e-15)
    assert np.allclose(df["temperature_k"], data[:, 3] + 273.15, rtol=1e-15)
    assert df.attrs["modulus"] == "tensile"
    # the file's own set column numbers the isotherms: the grouping by temperature finds the same sets
    sets = np.array([int(float(r[4])) for r in rows[2:]])
    assert df["isotherm"].nunique() == 21
    assert all(len(set(df["isotherm"][sets == s])) == 1 for s in set(sets))
    assert np.all(np.diff(df.groupby("isotherm")["isotherm_temperature_k"].first()) > 5.0)


def test_units_in_names_loss_factor_and_kelvin(tmp_path):
    p = _write(tmp_path, "freq [Hz],T [K],G' (kPa),tan_delta [-]\n1,300,500,0.5\n10,300.2,600,0.4\n"
                         "1,310,300,0.6\n10,310.1,350,0.55\n")
    df = read_dma_csv(p)
    assert df.attrs["modulus"] == "shear"
    assert np.allclose(df["storage_pa"], [5e5, 6e5, 3e5, 3.5e5])
    assert np.allclose(df["loss_pa"], [2.5e5, 2.4e5, 1.8e5, 3.5e5 * 0.55])
    assert list(df["isotherm"]) == [0, 0, 1, 1]


def test_units_argument_and_modulus_override(tmp_path):
    p = _write(tmp_path, "f,storage,loss,temp\n1,1,0.1,20\n10,2,0.2,20\n1,0.5,0.1,40\n10,1,0.2,40\n")
    with pytest.raises(ValueError, match="state the unit of column 'f'"):
        read_dma_csv(p, modulus="shear")
    df = read_dma_csv(p, modulus="shear", units={"f": "rad/s", "storage": "GPa", "loss": "GPa", "temp": "degC"})
    assert np.allclose(df["frequency_hz"][:2], np.array([1, 10]) / (2 * np.pi))
    assert np.allclose(df["storage_pa"][:2], [1e9, 2e9])
    with pytest.raises(ValueError, match="modulus"):
        read_dma_csv(p, units={"f": "Hz", "storage": "GPa", "loss": "GPa", "temp": "degC"})   # E or G?


def test_drifting_isotherms_grouped():
    t = np.array([20.0, 20.3, 19.8, 20.1, 27.5, 27.9, 27.2]) + 273.15
    assert list(group_isotherms(t)) == [0, 0, 0, 0, 1, 1, 1]
    assert list(group_isotherms(t, tolerance=0.35)) == [0, 0, 0, 0, 1, 2, 1]   # 27.5 -> 27.9 is a 0.4 K gap
    # a slow ramp chains far beyond the tolerance: refused, not silently merged
    with pytest.raises(ValueError, match="temperature_tolerance"):
        group_isotherms(np.arange(0.0, 10.0, 1.0) + 273.15, tolerance=1.5)


@pytest.mark.parametrize("old,new,match", [
    ("12,1.5,20.2", "12,abc,20.2", r"'abc' at line 4, column 'E_loss'"),
    ("12,1.5,20.2", "12,,20.2", r"'' at line 4, column 'E_loss'"),
    ("12,1.5,20.2", "12,nan,20.2", r"finite .*line 4, column 'E_loss'"),
    ("12,1.5,20.2", "-12,1.5,20.2", r"values > 0 in column 'E_stor'.*line 4"),
    ("12,1.5,20.2", "0,1.5,20.2", r"values > 0 in column 'E_stor'.*line 4"),
    ("12,1.5,20.2", "12,100,20.2", rf"at most {MAX_LOSS_FACTOR:g} times .*line 4, column 'E_loss'"),
    ("10,8,1.2,30.3", "1,8,1.2,30.3", r"each \(frequency, isotherm\) point once.*lines 7 and 8"),
    ("Hz,MPa,MPa,C", "Hz,MPa,,C", r"state the unit of column 'E_loss'"),
    ("Hz,MPa,MPa,C", "Hz,MPa,psi,C", r"unit among .*'psi'"),
])
def test_bad_data_names_line_and_column(tmp_path, old, new, match):
    p = _write(tmp_path, GOOD.replace(old, new))
    with pytest.raises(ValueError, match=match):
        read_dma_csv(p)


def test_one_temperature_missing_columns_and_paths(tmp_path):
    one = GOOD.replace("30.1", "20.1").replace("29.8", "20.0").replace("30.3", "20.3")
    one = one.replace("0.1,5,0.5", "0.2,5,0.5").replace("\n1,6,", "\n2,6,").replace("10,8,", "20,8,")
    with pytest.raises(ValueError, match="at least two isotherms"):
        read_dma_csv(_write(tmp_path, one))
    with pytest.raises(ValueError, match="temperature column"):
        read_dma_csv(_write(tmp_path, "f,E_stor,E_loss\nHz,MPa,MPa\n1,2,0.1\n", "b.csv"))
    with pytest.raises(ValueError, match="existing CSV"):
        read_dma_csv(tmp_path / "nope.csv")
    with pytest.raises(ValueError, match="modulus"):
        read_dma_csv(_write(tmp_path, GOOD, "c.csv"), modulus="bulk")


def test_good_file_reads(tmp_path):
    df = read_dma_csv(_write(tmp_path, GOOD))
    assert len(df) == 6 and list(df["isotherm"]) == [0, 0, 0, 1, 1, 1]
    assert np.allclose(df["isotherm_temperature_k"][:3], 20.0333333 + 273.15)
    assert list(df["line"]) == [3, 4, 5, 6, 7, 8]
