"""Issue 16: every input file goes through one reader (rocketperf.io.files).

Refused without being opened for reading: a folder, a named pipe (it would block forever), a
device (/dev/zero would be read without end), a name with a NUL; capped in size; UTF-8 with a
byte-order mark accepted, anything else named by its line and byte offset.  Errors never show a
line of a file's content, and a number no model can use is one line, not a traceback or a
silent inf.  Through the library and through ``rocketperf`` in this process: exit status 2,
one line ``rocketperf: error: ...``, nothing written.
"""
from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest
from support.cli import Run, cli
from support.vehicles import BASE, edit, write_vehicle

from rocketperf import InputError
from rocketperf.io import files, flightlog
from rocketperf.io.config import load_vehicle
from rocketperf.io.dragfiles import read_drag
from rocketperf.io.flightlog import read_log
from rocketperf.io.motors import read_motor

SECRET = "s3cret-Content"  # a word that no message may show


def refused(run: Run, *parts: str) -> str:
    """The run ended as a bad input does: status 2, one line on stderr, nothing on stdout."""
    assert run.returncode == 2, run
    lines = run.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith("rocketperf: error: "), run.stderr
    assert "Traceback" not in run.stderr and run.stdout == "", run
    assert "\0" not in run.stderr
    for part in parts:
        assert part in lines[0], lines[0]
    return lines[0]


def fly(tmp_path: Path, text: str, *extra: str) -> Run:
    """``rocketperf fly`` of the vehicle ``text`` with ``--csv``; the CSV must not be written."""
    path = write_vehicle(tmp_path / "v", text)
    out = tmp_path / "out.csv"
    run = cli("fly", str(path), "--csv", str(out), *extra)
    if run.returncode != 0:
        assert not out.exists()
    return run


def _fifo(tmp_path: Path, name: str) -> Path:
    if not hasattr(os, "mkfifo"):
        pytest.skip("no named pipes on this platform")
    path = tmp_path / name
    os.mkfifo(path)
    return path


def _returns_soon(call, *args):
    """``call(*args)`` in a thread that must end within 20 s (a FIFO opened for reading blocks)."""
    box: dict[str, BaseException] = {}

    def target():
        try:
            call(*args)
        except BaseException as err:
            box["err"] = err

    thread = threading.Thread(target=target, daemon=True)
    thread.start()
    thread.join(20)
    assert not thread.is_alive(), f"{call.__name__} blocked"
    return box.get("err")


# ------------------------------------------------------------------ 1. one reader, refusing

def test_a_fifo_is_refused_without_blocking(tmp_path):
    fifo = _fifo(tmp_path, "pipe.csv")
    for reader in (read_drag, read_motor, read_log, files.read_toml):
        err = _returns_soon(reader, fifo)
        assert isinstance(err, InputError) and "named pipe (FIFO), not a regular file" in str(err), err
    err = _returns_soon(load_vehicle, fifo)  # a vehicle must be a file or a preset's name
    assert isinstance(err, InputError) and "not a file" in str(err), err
    refused(fly(tmp_path, edit('drag = "drag.csv"', f'drag = "{fifo}"')), "key drag", "named pipe")
    refused(cli("compare", "rrc-2018", str(fifo)), "named pipe")


@pytest.mark.parametrize("path, kind", [("/dev/zero", "a character device"), ("/dev/null", "a character device")])
def test_a_device_is_refused(tmp_path, path, kind):
    if not os.path.exists(path):
        pytest.skip(f"no {path} here")
    with pytest.raises(InputError, match=kind):
        files.read_bytes(path, limit=files.TABLE_LIMIT)
    refused(fly(tmp_path, edit('drag = "drag.csv"', f'drag = "{path}"')), "key drag", kind)
    refused(cli("compare", "rrc-2018", path), kind)
    refused(cli("montecarlo", "rrc-2018", "-n", "2", "--dispersions", path), kind)


def test_a_directory_is_refused(tmp_path):
    (tmp_path / "folder.csv").mkdir()
    with pytest.raises(InputError, match="a directory, not a regular file"):
        read_drag(tmp_path / "folder.csv")
    refused(cli("compare", "rrc-2018", str(tmp_path)), "a directory")


def test_a_symbolic_link_to_a_file_is_read(tmp_path):
    target = write_vehicle(tmp_path / "v")
    link = tmp_path / "link.csv"
    link.symlink_to(target.parent / "drag.csv")
    assert read_drag(link).mach[0] == read_drag(target.parent / "drag.csv").mach[0]


def test_sizes_are_capped(tmp_path):
    path = tmp_path / "f.txt"
    path.write_bytes(b"x" * 11)
    assert files.read_bytes(path, limit=11) == b"x" * 11
    with pytest.raises(InputError, match="larger than 10 bytes"):
        files.read_bytes(path, limit=10)
    # a vehicle file over 1 MiB (a comment that long), by the command line
    big = BASE + "#" + "x" * files.TOML_LIMIT + "\n"
    refused(fly(tmp_path, big), "larger than 1 MiB")
    assert files.TOML_LIMIT == 2 ** 20 and files.TABLE_LIMIT == 16 * 2 ** 20 and files.LOG_LIMIT == 64 * 2 ** 20


def test_the_limits_of_motor_drag_and_log_files(tmp_path, monkeypatch):
    # the readers take the limit of their kind of file at the time of reading
    monkeypatch.setattr(files, "TABLE_LIMIT", 64)
    drag = tmp_path / "drag.csv"
    drag.write_text("0, 0.4\n" * 20)
    with pytest.raises(InputError, match="larger than 64 bytes"):
        read_drag(drag)
    monkeypatch.setattr(flightlog, "LOG_LIMIT", 64)
    with pytest.raises(InputError, match="the log is larger than 64 bytes"):
        read_log(drag)


def test_a_nul_in_a_path_is_one_clean_line(tmp_path):
    with pytest.raises(InputError, match="NUL character"):
        files.read_bytes("a\0b", limit=10)
    refused(cli("fly", "rocket\0.toml"), "rocket\\x00.toml", "NUL character")
    refused(fly(tmp_path, edit('drag = "drag.csv"', 'drag = "drag\\u0000.csv"')), "key drag", "NUL character")
    refused(cli("compare", "rrc-2018", "log\0.csv"), "NUL character")


def test_a_byte_order_mark_is_accepted(tmp_path):
    run = fly(tmp_path, "\ufeff" + BASE)  # was "Invalid statement (at line 1, column 1)"
    assert run.returncode == 0, run.stderr
    path = write_vehicle(tmp_path / "w")
    (path.parent / "drag.csv").write_text("\ufeff" + (path.parent / "drag.csv").read_text())
    dispersions = tmp_path / "d.toml"
    dispersions.write_text('\ufeff[dispersions]\n"stage.1.isp" = { sigma = 1.0 }\n', encoding="utf-8")
    assert len(load_vehicle(path).vehicle.stages[0].aero.mach) == len(read_drag(tmp_path / "v" / "drag.csv").mach)
    assert files.read_toml(dispersions) == {"dispersions": {"stage.1.isp": {"sigma": 1.0}}}


def test_text_that_is_not_utf8_names_its_line_and_byte(tmp_path):
    with pytest.raises(InputError, match=r"line 2: not UTF-8 text \(invalid start byte at byte offset 4\)"):
        files.decode(b"a=1\n\xff\n", "f.toml")
    with pytest.raises(InputError, match=r"line 1: not UTF-8 text .* byte offset 3"):
        files.decode(b"\xef\xbb\xbf\xff", "f.toml")  # the offset counts the mark
    latin = write_vehicle(tmp_path / "latin")
    latin.write_bytes(BASE.encode().replace(b"test rocket", b"test rock\xe9t", 1))  # Latin-1
    refused(cli("fly", str(latin)), "line 1: not UTF-8 text (invalid continuation byte at byte offset 17)")
    bad = tmp_path / "d.toml"
    bad.write_bytes(b'[dispersions]\n"stage.1.isp" = { sigma = 1 } # \xe9\n')
    refused(cli("montecarlo", "rrc-2018", "-n", "2", "--dispersions", str(bad)), "line 2", "byte offset")
    drag = tmp_path / "latin.csv"
    drag.write_bytes(b"# Mach, C\xe9\n0, 0.4\n1, 0.5\n")
    with pytest.raises(InputError, match="line 1: not UTF-8 text"):
        read_drag(drag)


# ------------------------------------------------------------------ 2. no content in errors

def _secret_file(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / name
    path.write_text(text.replace("SECRET", SECRET), encoding="utf-8")
    return path


@pytest.mark.parametrize("text", [
    "root:x:0:0:SECRET:/root:/bin/bash\nother:SECRET\n",  # one field a row (/etc/passwd)
    "SECRET words\nmore SECRET\n",  # two fields: the first is not a number
    "0, 0.4\n1, SECRET\n",  # a bad cell
    "0, 0.4\n1, 0.5, SECRET\n",  # a row of three
])
def test_a_drag_table_error_never_shows_its_content(tmp_path, text):
    path = _secret_file(tmp_path, "drag.csv", text)
    with pytest.raises(InputError) as err:
        read_drag(path)
    assert SECRET not in str(err.value) and ", line " in str(err.value)
    line = refused(fly(tmp_path, edit('drag = "drag.csv"', f'drag = "{path}"')), "key drag")
    assert SECRET not in line


@pytest.mark.parametrize("name, text", [
    ("m.csv", "t, F\n0, 0\n0.1, SECRET\n"),
    ("m.csv", "0, 0\n0.1, 5, SECRET\n"),
    ("m.eng", "SECRET 29 98 0.0322 0.0832 AT\n0.1 5\n0.5 0\n"),  # a header of 6 fields
    ("m.eng", "F50T 29 98 6 SECRET 0.0832 AT\n0.1 5\n0.5 0\n"),
    ("m.rse", '<engine-database><engine-list><engine code="X" propWt="SECRET"><data>'
              '<eng-data t="0" f="1"/></data></engine></engine-list></engine-database>'),
])
def test_a_motor_file_error_never_shows_its_content(tmp_path, name, text):
    with pytest.raises(InputError) as err:
        read_motor(_secret_file(tmp_path, name, text))
    assert SECRET not in str(err.value)


@pytest.mark.parametrize("text, option", [
    ("SECRET_a,SECRET_b\n1,2\n3,4\n", ()),  # no time column among the header's names
    ("time,SECRET\n1,2\n3,4\n", ("--altitude-column", "height")),
    ("time,altitude\nSECRET,x\nSECRET,y\n", ()),  # no row with numbers
])
def test_a_log_error_never_shows_its_content(tmp_path, text, option):
    path = _secret_file(tmp_path, "log.csv", text)
    line = refused(cli("compare", "rrc-2018", str(path), *option))
    assert SECRET not in line


def test_a_long_value_is_shortened(tmp_path):
    line = refused(fly(tmp_path, edit('structure_mass = "55 lb"', f'structure_mass = "{"9" * 500} lbs"')))
    assert "9" * 100 not in line and "..." in line


# ------------------------------------------------------------------ 3. one line, never a traceback

def test_integers_of_hundreds_or_thousands_of_digits(tmp_path):
    line = refused(fly(tmp_path, edit("isp = 197", "isp = " + "9" * 400)), "key isp", "integer of 400 digits")
    assert "9" * 30 not in line
    refused(fly(tmp_path, edit("isp = 197", "isp = " + "9" * 5000)), "more than 4300 digits")
    refused(fly(tmp_path, BASE + '\n[planet]\ng0 = ' + "9" * 400 + "\n"), "key g0", "integer of 400 digits")
    refused(cli("montecarlo", str(write_vehicle(tmp_path / "m", BASE + '\n[dispersions]\n"stage.1.isp" = '
                                                 '{ sigma = ' + "9" * 400 + " }\n")), "-n", "2"),
            "dispersion 'stage.1.isp', key sigma", "too large")


@pytest.mark.parametrize("edit_of, parts", [
    (("[[stage]]", "[planet]\nradius = 1e308\n\n[[stage]]"), ["planet, key radius", "plausible range"]),
    (("[[stage]]", "[planet]\nradius = \"1e306 km\"\n\n[[stage]]"), ["planet, key radius", "too large"]),
    (('drag = "drag.csv"', "cd = 1e308"), ["stage 1, key cd", "plausible range [0, 100]"]),
    (('motor = "o3400.eng"', "thrust = 1e308"), ["stage 1, key thrust", "plausible range"]),
    (('structure_mass = "55 lb"', "structure_mass = 1e300"), ["key structure_mass", "plausible range"]),
    (("isp = 197", "isp = 1e6"), ["key isp", "[1, 10000] s"]),
    (("elevation = 87", "elevation = 87\nturn_altitude = 1e100"), ["launch, key turn_altitude"]),
    (("density = 1.1084", "pressure = 1e300"), ["site, key pressure", "plausible range"]),
])
def test_huge_finite_inputs_are_refused(tmp_path, edit_of, parts):
    # with -W error (pytest's filterwarnings) a numpy overflow warning would fail the test too
    refused(fly(tmp_path, edit(*edit_of)), *parts)


def test_huge_values_in_motor_drag_and_log_files(tmp_path):
    folder = tmp_path / "v"
    write_vehicle(folder)
    (folder / "big.csv").write_text("time, thrust\n0, 0\n0.5, 1e308\n1, 0\n")
    refused(fly(tmp_path, edit('motor = "o3400.eng"', 'motor = "big.csv"')), "key motor", "big.csv, line 3: thrust")
    (folder / "cd.csv").write_text("0, 0.4\n1, 1e308\n")
    refused(fly(tmp_path, edit('drag = "drag.csv"', 'drag = "cd.csv"')), "key drag", "cd.csv, line 2")
    log = tmp_path / "log.csv"
    log.write_text("time,altitude\n0,0\n1,10\n2,-1e308\n3,30\n4,20\n")
    refused(cli("compare", "rrc-2018", str(log)), "log.csv, line 4: altitude", "plausible range")


def test_a_log_cell_over_the_csv_field_limit(tmp_path):
    log = tmp_path / "log.csv"
    log.write_text("time,altitude\n0,0\n1," + "7" * 131_073 + "\n2,4\n3,9\n4,16\n")
    line = refused(cli("compare", "rrc-2018", str(log)), "log.csv, line 3", "field limit")
    assert "7" * 50 not in line
