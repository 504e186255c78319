"""Issue 12, the site's real air: a site given by altitude and temperature gets its density from
the ideal gas law with the U.S. Standard Atmosphere 1976 pressure there (test 3); a density alone
is still accepted; a density and a temperature that the standard pressure contradicts are kept,
with a warning (thesis correction 3.2, docs/thesis-corrections.md)."""
from __future__ import annotations

import pytest
from support.vehicles import BASE, write_vehicle

from rocketperf.cli import main
from rocketperf.io.air import site_air_warnings, site_pressure, standard_pressure
from rocketperf.io.config import load_vehicle

SITE = '[site]\naltitude = "1400.556 m"\ntemperature = "37 degC"\ndensity = 1.1084\n'

# U.S. Standard Atmosphere, 1976 (NOAA-S/T 76-1562), Part 4, Table I (geometric altitude):
# altitude [m], temperature [K], pressure [Pa], density [kg/m^3].
TABLE = [
    (0.0, 288.150, 1.01325e5, 1.2250),
    (1_000.0, 281.651, 8.9876e4, 1.1117),
    (2_000.0, 275.154, 7.9501e4, 1.0066),
    (5_000.0, 255.676, 5.4048e4, 0.73643),
    (10_000.0, 223.252, 2.6500e4, 0.41351),
]


def _site(tmp_path, text: str):
    return load_vehicle(write_vehicle(tmp_path, BASE.replace(SITE, text, 1))).site


def test_base_vehicle_has_the_site_this_file_replaces():
    assert SITE in BASE


@pytest.mark.parametrize("z,T,p,rho", TABLE)
def test_density_from_altitude_and_standard_temperature_is_the_standard_table(tmp_path, z, T, p, rho):
    """Test 3: at the standard's temperature for an altitude, the derived density is the table's."""
    site = _site(tmp_path, f'[site]\naltitude = "{z} m"\ntemperature = "{T} K"\n')
    assert site.density == pytest.approx(rho, rel=1e-4)
    assert standard_pressure(z) == pytest.approx(p, rel=1e-4)
    assert site_air_warnings(site) == []  # consistent by construction


def test_a_given_pressure_and_a_density_alone_are_used_as_given(tmp_path):
    # 90 kPa at 300 K: rho = 90000 / (287.05 * 300) = 1.045114 (hand-worked)
    site = _site(tmp_path, '[site]\naltitude = "1000 m"\ntemperature = "300 K"\npressure = "90 kPa"\n')
    assert site.density == pytest.approx(1.045114, rel=1e-6)
    site = _site(tmp_path, '[site]\naltitude = "1000 m"\ndensity = 1.1\n')
    assert site.density == 1.1
    site = _site(tmp_path, '[site]\naltitude = "0 m"\n')  # nothing on the air: the thesis's SATP default
    assert site.density == 1.225


def test_the_thesis_site_is_kept_but_warned(tmp_path):
    """Thesis Table 3: 37 degC and 1.1084 kg/m^3 at 1,400.556 m; 1.1084 * 287.05 * 310.15 =
    98,679 Pa by hand, where the 1976 standard gives 85,6xx Pa at 1,400 m (Table I: 85,598 Pa)."""
    site = _site(tmp_path, SITE)
    assert site.density == 1.1084
    assert site_pressure(site) == pytest.approx(98_679.3, rel=1e-5)
    assert standard_pressure(1400.0) == pytest.approx(8.5598e4, rel=1e-4)
    (w,) = site_air_warnings(site)
    assert "98.7 kPa" in w and "85.6 kPa" in w and "density is kept" in w


def test_the_standard_day_at_sea_level_is_not_warned(tmp_path):
    """The SATP presets' 25 degC and 1.225 kg/m^3 at 0 m imply 104.8 kPa: 3.5 % off 101.325 kPa."""
    site = _site(tmp_path, '[site]\naltitude = "0 m"\ntemperature = "25 degC"\ndensity = 1.225\n')
    assert site_air_warnings(site) == []


def test_fly_prints_the_site_air_and_warns_on_the_thesis_site(capsys):
    assert main(["fly", "rrc-2018", "--until", "apogee"]) == 0
    out, err = capsys.readouterr()
    # p = 1.1084 * 287.05 * 310.15 = 98.68 kPa (hand-worked)
    assert "p 98.68 kPa, T 310.15 K (37.0 degC), rho 1.1084 kg/m^3" in out
    assert "site air" in err and "85.6 kPa" in err
    assert main(["fly", "rrc-2018-satp", "--until", "apogee"]) == 0
    out, err = capsys.readouterr()
    # 1.225 * 287.05 * 298.15 = 104.84 kPa (hand-worked)
    assert "p 104.84 kPa, T 298.15 K (25.0 degC), rho 1.225 kg/m^3" in out and "site air" not in err
