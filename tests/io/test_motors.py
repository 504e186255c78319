"""Tests of rocketperf.io.motors on small hand-made files."""

from pathlib import Path

import numpy as np
import pytest

from rocketperf.errors import InputError
from rocketperf.io.motors import FORMATS, MotorData, read_motor

TWO_ENG = """\
; two motors, hand made
F50T 29 98 4-6-9 0.0322 0.0832 Aerotech
0.01 40.0
0.5 60.0
1.1 0.0

; the second one starts at t = 0
K550W 54 410 P 0.919 1.487 AT ; trailing comment
0 0
0.05 600
1.5 550.5
3.0 0
"""

TWO_RSE = """\
<engine-database>
  <engine-list>
    <engine code="H128W" mfg="Aerotech" propWt="94.0" initWt="206.0">
      <comments>hand made</comments>
      <data>
        <eng-data t="0.0" f="0.0" m="94.0"/>
        <eng-data t="0.1" f="150.0" m="90.0"/>
        <eng-data t="1.4" f="0.0" m="0.0"/>
      </data>
    </engine>
    <engine code="G80T" mfg="Aerotech" propWt="62.5" initWt="120.0">
      <data>
        <eng-data t="0.05" f="90.0"/>
        <eng-data t="1.0" f="0.0"/>
      </data>
    </engine>
  </engine-list>
</engine-database>
"""

ONE_ENG = "; one motor\nF50T 29 98 6 0.0322 0.0832 AT\n0.01 40\n0.5 60\n1.1 0\n"


def write(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def fails(path: Path, *parts: str, name: str | None = None) -> str:
    """Read `path`, expect InputError naming the file and `parts`."""
    with pytest.raises(InputError) as err:
        read_motor(path, name)
    msg = str(err.value)
    assert msg.startswith(str(path)), msg
    for part in parts:
        assert part in msg, msg
    return msg


# --- RASP .eng -----------------------------------------------------------------

def test_eng_two_motors_by_name(tmp_path: Path) -> None:
    path = write(tmp_path, "two.eng", TWO_ENG)
    f50 = read_motor(path, "f50t")
    assert isinstance(f50, MotorData) and f50.name == "F50T"
    np.testing.assert_array_equal(f50.times, [0.0, 0.01, 0.5, 1.1])  # (0, 0) added
    np.testing.assert_array_equal(f50.thrusts, [0.0, 40.0, 60.0, 0.0])
    assert (f50.propellant_mass, f50.total_mass) == (0.0322, 0.0832)
    k550 = read_motor(str(path), "K550W")
    np.testing.assert_array_equal(k550.times, [0.0, 0.05, 1.5, 3.0])
    np.testing.assert_array_equal(k550.thrusts, [0.0, 600.0, 550.5, 0.0])
    assert (k550.propellant_mass, k550.total_mass) == (0.919, 1.487)


def test_eng_single_motor_needs_no_name_and_suffix_case_is_ignored(
        tmp_path: Path) -> None:
    motor = read_motor(write(tmp_path, "one.ENG", ONE_ENG))
    assert motor.name == "F50T" and motor.times.dtype == float
    with pytest.raises(ValueError):
        motor.thrusts[1] = 0.0  # read-only


def test_eng_several_motors_need_a_name(tmp_path: Path) -> None:
    fails(write(tmp_path, "two.eng", TWO_ENG), "holds 2 motors", "F50T, K550W")


def test_eng_unknown_name_lists_the_names(tmp_path: Path) -> None:
    fails(write(tmp_path, "two.eng", TWO_ENG), "no motor named 'J90'",
          "F50T, K550W", name="J90")


def test_eng_bad_thrust_names_the_line(tmp_path: Path) -> None:
    text = TWO_ENG.replace("0.05 600", "0.05 4x5")
    msg = fails(write(tmp_path, "motor.eng", text), "line 10", "thrust is not a number")
    assert msg.startswith(f"{tmp_path / 'motor.eng'}, line 10: thrust is not a number")
    assert "4x5" not in msg  # issue 16: the line and the problem, never the file's content


def test_eng_non_finite_thrust(tmp_path: Path) -> None:
    fails(write(tmp_path, "m.eng", ONE_ENG.replace("0.5 60", "0.5 nan")),
          "line 4", "thrust is not finite")


def test_eng_header_needs_seven_fields(tmp_path: Path) -> None:
    text = ONE_ENG.replace("F50T 29 98 6 0.0322 0.0832 AT", "F50T 29 98 0.0322 0.0832 AT")
    fails(write(tmp_path, "m.eng", text), "line 2", "6 fields", "expected 7")


def test_eng_header_numbers_parse(tmp_path: Path) -> None:
    text = ONE_ENG.replace("0.0322 0.0832", "0.0322 heavy")
    fails(write(tmp_path, "m.eng", text), "line 2", "total mass is not a number")


def test_eng_propellant_heavier_than_motor(tmp_path: Path) -> None:
    text = ONE_ENG.replace("0.0322 0.0832", "0.0900 0.0832")
    fails(write(tmp_path, "m.eng", text), "line 2", "exceeds the total mass")


def test_eng_times_strictly_increasing(tmp_path: Path) -> None:
    text = ONE_ENG.replace("0.5 60", "0.01 60")
    fails(write(tmp_path, "m.eng", text), "line 4", "time 0.01 is not after",
          "line 3", "strictly increasing")


def test_eng_negative_thrust(tmp_path: Path) -> None:
    fails(write(tmp_path, "m.eng", ONE_ENG.replace("0.5 60", "0.5 -60")),
          "line 4", "thrust -60 is negative", ">= 0")


def test_eng_no_positive_thrust(tmp_path: Path) -> None:
    text = "F0 29 98 6 0.01 0.05 AT\n0 0\n1 0\n"
    fails(write(tmp_path, "m.eng", text), "motor 'F0'", "no positive thrust")


def test_eng_missing_final_zero(tmp_path: Path) -> None:
    fails(write(tmp_path, "m.eng", ONE_ENG.replace("1.1 0", "1.1 5")),
          "motor 'F50T'", "line 2", "does not end with a zero-thrust point")


def test_eng_data_after_the_end(tmp_path: Path) -> None:
    fails(write(tmp_path, "m.eng", ONE_ENG + "1.2 3\n"), "line 6",
          "data point after the zero-thrust point", "'F50T'")


def test_eng_wrong_field_count_in_data(tmp_path: Path) -> None:
    fails(write(tmp_path, "m.eng", ONE_ENG.replace("0.5 60", "0.5 60 7")),
          "line 4", "3 fields", "expected 2")


def test_eng_without_motor(tmp_path: Path) -> None:
    fails(write(tmp_path, "m.eng", "; only comments\n\n"), "no motor found")


# --- RockSim .rse -------------------------------------------------------------

def test_rse_two_engines_by_code(tmp_path: Path) -> None:
    path = write(tmp_path, "two.rse", TWO_RSE)
    h128 = read_motor(path, "h128w")
    assert h128.name == "H128W"
    np.testing.assert_array_equal(h128.times, [0.0, 0.1, 1.4])
    np.testing.assert_array_equal(h128.thrusts, [0.0, 150.0, 0.0])
    assert h128.propellant_mass == pytest.approx(0.094, rel=1e-15)  # 94.0 g
    assert h128.total_mass == pytest.approx(0.206, rel=1e-15)  # 206.0 g
    g80 = read_motor(path, "G80T")
    np.testing.assert_array_equal(g80.times, [0.0, 0.05, 1.0])  # (0, 0) added
    np.testing.assert_array_equal(g80.thrusts, [0.0, 90.0, 0.0])
    assert g80.propellant_mass == pytest.approx(0.0625, rel=1e-15)


def test_rse_name_rules(tmp_path: Path) -> None:
    path = write(tmp_path, "two.rse", TWO_RSE)
    fails(path, "holds 2 motors", "H128W, G80T", "by code")
    fails(path, "no motor named 'X1'", "H128W, G80T", name="X1")


def test_rse_without_masses(tmp_path: Path) -> None:
    text = TWO_RSE.replace(' propWt="94.0" initWt="206.0"', "")
    motor = read_motor(write(tmp_path, "m.rse", text), "H128W")
    assert motor.propellant_mass is None and motor.total_mass is None


def test_rse_malformed_xml_names_the_line(tmp_path: Path) -> None:
    text = TWO_RSE.replace("</data>\n    </engine>\n    <engine code=\"G80T\"",
                           "\n    </engine>\n    <engine code=\"G80T\"")
    fails(write(tmp_path, "m.rse", text), "line 10", "malformed XML", "mismatched tag")


def test_rse_bad_attribute(tmp_path: Path) -> None:
    text = TWO_RSE.replace('t="0.1" f="150.0"', 't="0.1" f="lots"')
    fails(write(tmp_path, "m.rse", text), "engine 'H128W'", "<eng-data> #2",
          "thrust f is not a number", name="H128W")


def test_rse_bad_mass_attribute(tmp_path: Path) -> None:
    text = TWO_RSE.replace('propWt="62.5"', 'propWt="6x"')
    fails(write(tmp_path, "m.rse", text), "engine 'G80T'", "propWt [g] is not a number",
          name="H128W")


def test_rse_missing_code_and_missing_engines(tmp_path: Path) -> None:
    text = TWO_RSE.replace('code="G80T" ', "")
    fails(write(tmp_path, "a.rse", text), "<engine> #2", "missing attribute 'code'")
    fails(write(tmp_path, "b.rse", "<engine-database/>"), "no <engine> element")


def test_rse_decreasing_time(tmp_path: Path) -> None:
    text = TWO_RSE.replace('t="1.4"', 't="0.05"')
    fails(write(tmp_path, "m.rse", text), "<eng-data> #3", "not after",
          "<eng-data> #2", name="H128W")


# --- CSV -------------------------------------------------------------------------

def test_csv_with_header_and_comments(tmp_path: Path) -> None:
    text = "# exported\nTime (s), Thrust (N)\n0.0, 0\n0.1,120.5\n# mid\n0.9 ; 80\n1.2\t0\n"
    motor = read_motor(write(tmp_path, "curve.csv", text))
    assert motor.name == "curve"
    np.testing.assert_array_equal(motor.times, [0.0, 0.1, 0.9, 1.2])
    np.testing.assert_array_equal(motor.thrusts, [0.0, 120.5, 80.0, 0.0])
    assert motor.propellant_mass is None and motor.total_mass is None


def test_csv_without_header_gets_name_and_zero_start(tmp_path: Path) -> None:
    motor = read_motor(write(tmp_path, "c.CSV", "0.2,10\n0.4,0\n"), "Custom")
    assert motor.name == "Custom"
    np.testing.assert_array_equal(motor.times, [0.0, 0.2, 0.4])


def test_csv_bad_value_names_the_line(tmp_path: Path) -> None:
    fails(write(tmp_path, "c.csv", "t,F\n0,0\n0.1,4x5\n"), "line 3", "thrust is not a number")


def test_csv_wrong_column_count(tmp_path: Path) -> None:
    fails(write(tmp_path, "c.csv", "0,0\n0.1,5,6\n"), "line 2", "3 columns",
          "expected 2: time, thrust")


def test_csv_empty(tmp_path: Path) -> None:
    fails(write(tmp_path, "c.csv", "# nothing\ntime,thrust\n"), "no data rows")


# --- dispatch and files ----------------------------------------------------------

def test_formats_registry() -> None:
    assert sorted(FORMATS) == [".csv", ".eng", ".rse"]


def test_unknown_suffix_lists_supported(tmp_path: Path) -> None:
    fails(write(tmp_path, "m.txt", ONE_ENG), "'.txt'", ".eng, .rse, .csv")


def test_missing_file_and_directory(tmp_path: Path) -> None:
    fails(tmp_path / "absent.eng", "cannot read the file")
    (tmp_path / "dir.rse").mkdir()
    fails(tmp_path / "dir.rse", "cannot read the file")
