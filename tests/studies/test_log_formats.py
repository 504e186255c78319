"""Issue 12 test 5 (logs part): `compare` recognises an altimeter's export by its header and
reports it. Each sample is written here from the format's published header: OpenRocket's CSV
export (a commented header '# Time (s),Altitude (ft),...', then '# Event ... occurred at t=...'
comment lines among the rows) and Altus Metrum AltosUI's CSV export (header
'#version,serial,flight,call,time,clock,rssi,lqi,state,state_name,acceleration,pressure,altitude,
height,...', 'altitude' above sea level and 'height' above the pad, in m). The rows are the
simulation's own flight, so the comparison must give zero error."""
from __future__ import annotations

import math

import numpy as np
import pytest

from rocketperf import ConstantCD, ConstantThrust, Launch, Planet, Settings, Site, Stage, Vehicle, simulate
from rocketperf.cli import build_parser
from rocketperf.io.flightlog import read_log
from rocketperf.studies import compare_log

FT = 0.3048  # exact (NIST SP 811)
AREA = math.pi * 0.155194 ** 2 / 4
VEHICLE = Vehicle(name="preset-3 stage", stages=(Stage(isp=197.0, area=AREA, structure_mass=24.0,
                                                      propellant_mass=10.6,
                                                      propulsion=ConstantThrust(thrust=4690.0),
                                                      aero=ConstantCD(cd=0.5)),))
PAD = 1300.0  # [m] above sea level: the AltosUI sample's 'altitude' column is MSL


@pytest.fixture(scope="module")
def flight():
    return simulate(VEHICLE, Site(), Launch(), Planet(), Settings(method="rk4", step=0.01))


def _until_apogee(flight):
    k = int(np.argmax(flight.altitude))
    return flight.time[: k + 40], flight.altitude[: k + 40]


def test_openrocket_csv_export_in_feet(tmp_path, flight):
    t, h = _until_apogee(flight)
    lines = ["# Time (s),Altitude (ft),Vertical velocity (ft/s),Total velocity (ft/s)",
             "# Event IGNITION occurred at t=0 seconds", "# Event LAUNCH occurred at t=0 seconds"]
    for k, (ti, hi) in enumerate(zip(t, h, strict=True)):
        if k == 5:
            lines.append(f"# Event LIFTOFF occurred at t={ti!r} seconds")
        lines.append(f"{float(ti)!r},{float(hi) / FT!r},0,0")
    path = tmp_path / "openrocket.csv"
    path.write_text("\n".join(lines) + "\n")
    log = read_log(path)
    assert log.format == "OpenRocket CSV export" and log.units == "ft"
    assert log.altitude_column == "Altitude (ft)"
    np.testing.assert_allclose(log.altitude, h, rtol=1e-12, atol=1e-9)
    cmp = compare_log(flight, log)
    assert cmp.apogee_error_m == pytest.approx(0.0, abs=1e-6)
    assert any("OpenRocket CSV export" in n for n in cmp.notes)


def test_altosui_csv_uses_height_above_the_pad(tmp_path, flight):
    t, h = _until_apogee(flight)
    head = ("#version,serial,flight,call,time,clock,rssi,lqi,state,state_name,acceleration,pressure,"
            "altitude,height,speed,temperature,battery_voltage")
    rows = [f"2, 4321, 7,N0CALL, {float(ti)!r}, {float(ti)!r}, -70, 40, 3, boost, 0.0, 90000.0, "
            f"{PAD + float(hi)!r}, {float(hi)!r}, 0.0, 21.0, 3.9" for ti, hi in zip(t, h, strict=True)]
    path = tmp_path / "altos.csv"
    path.write_text(head + "\n" + "\n".join(rows) + "\n")
    log = read_log(path)
    assert log.format == "Altus Metrum AltosUI CSV export" and log.altitude_column == "height"
    np.testing.assert_allclose(log.altitude, h, rtol=1e-12, atol=1e-9)  # not the MSL 'altitude'
    cmp = compare_log(flight, log)
    assert cmp.apogee_error_m == pytest.approx(0.0, abs=1e-6)
    assert any("AltosUI" in n for n in cmp.notes)


def test_a_plain_log_is_generic_and_the_columns_can_be_named(tmp_path):
    path = tmp_path / "plain.csv"
    path.write_text("t,alt_ft,alt_m\n0,0,0\n1,100,30.48\n2,50,15.24\n3,0,0\n")
    log = read_log(path)
    assert log.format == "generic" and log.units == "ft"
    log = read_log(path, altitude_column="alt_m", units="m")
    np.testing.assert_allclose(log.altitude, [0.0, 30.48, 15.24, 0.0], rtol=1e-15)


def test_compare_takes_units_as_well_as_log_units():
    for flag in ("--units", "--log-units"):
        args = build_parser().parse_args(["compare", "rrc-2018", "log.csv", flag, "ft",
                                          "--time-column", "Time", "--altitude-column", "2"])
        assert (args.log_units, args.time_column, args.altitude_column) == ("ft", "Time", "2")
