"""Every rejection raises ValueError with the command line's message; other
failures RuntimeError; nothing is left behind either way.

The bad cases are tests/data/bad/ (the command line's own list: each
*.expected holds the lines its stderr must contain, checked there by
tests/e2e/cli_test.cpp); the option messages are those `heron run` prints.
"""

import pathlib

import pytest

import heron
from conftest import SOURCE, heron_cli

BAD = SOURCE / "tests" / "data" / "bad"
BAD_CASES = sorted(p.name for p in BAD.iterdir() if p.suffix in (".toml", ".deck"))
GOOD = SOURCE / "configs" / "h34-level-flight.toml"


def expected_lines(name):
    text = (BAD / name).with_suffix(".expected").read_text()
    return [line.rstrip() for line in text.splitlines() if line.strip()]


def test_the_bad_inputs_directory_has_cases():
    assert len(BAD_CASES) > 50


@pytest.mark.parametrize("name", BAD_CASES)
def test_a_bad_case_raises_value_error_with_the_command_lines_message(name, private_tmp, monkeypatch):
    monkeypatch.chdir(BAD)  # the messages name the file as given
    mode = "heron1" if name.startswith("heron1-") else "exact"
    with pytest.raises(ValueError) as raised:
        heron.run(name, mode=mode)
    for line in expected_lines(name):
        assert line in str(raised.value)
    assert list(private_tmp.iterdir()) == []


OPTION_CASES = [
    ({"mode": "fast"}, ["--mode", "fast"]),
    ({"harmonics": 0}, ["--harmonics", "0"]),
    ({"harmonics": 1001}, ["--harmonics", "1001"]),
    ({"threads": -1}, ["--threads", "-1"]),
    ({"samples": 12}, ["--samples", "12"]),
    ({"as_printed": True}, ["--as-printed"]),
    ({"terms": "monopole"}, ["--terms", "monopole"]),
    ({"aeroplane": True}, ["--aeroplane"]),  # a snapshot case: no EPNL
]


@pytest.mark.parametrize("options,flags", OPTION_CASES, ids=[str(o) for o, _ in OPTION_CASES])
def test_a_bad_option_raises_value_error_with_the_command_lines_message(options, flags, private_tmp):
    cli = heron_cli("run", GOOD, "-o", private_tmp / "never.h5", *flags)
    assert cli.returncode == 2
    message = cli.stderr.splitlines()[0].removeprefix("heron: error: ")
    with pytest.raises(ValueError) as raised:
        heron.run(GOOD, **options)
    assert str(raised.value) == message
    assert list(private_tmp.iterdir()) == []


@pytest.mark.parametrize("options,match", [
    ({"harmonics": 2.5}, "--harmonics: Value 2.5 could not be converted"),
    ({"harmonics": "ten"}, "--harmonics: Value ten could not be converted"),
    ({"harmonics": True}, "--harmonics: Value True could not be converted"),
    ({"free_field": "yes"}, "--free-field: expected True or False, found 'yes'"),
    ({"mode": 1}, "--mode: expected a str, found 1"),
])
def test_an_option_of_the_wrong_type_raises_value_error(options, match):
    with pytest.raises(ValueError, match=match):
        heron.run(GOOD, **options)


def test_an_unknown_option_raises_type_error():
    with pytest.raises(TypeError):
        heron.run(GOOD, compression=3)


def test_a_bad_environment_raises_value_error_as_the_command_line_exits(monkeypatch):
    for variable, value in (("HERON_SIMD", "avx9"), ("HERON_GRAIN", "0"), ("HERON_TEST_HOLD", "nowhere")):
        monkeypatch.setenv(variable, value)
        cli = heron_cli("run", GOOD, "--csv", "/dev/null")
        assert cli.returncode == 2
        with pytest.raises(ValueError) as raised:
            heron.run(GOOD)
        assert f"heron: error: {raised.value}" == cli.stderr.strip()
        monkeypatch.delenv(variable)


def dict_case():
    import tomllib
    with open(GOOD, "rb") as f:
        return tomllib.load(f)


def test_a_bad_dict_names_the_key_path():
    case = dict_case()
    case["rotor"][0]["blades"] = 0
    with pytest.raises(ValueError, match=r"<case dict>:\d+:\d+: rotor\[0\]\.blades: expected"):
        heron.run(case)


def test_an_unknown_key_in_a_dict_is_refused():
    case = dict_case()
    case["rotor"][0]["blade_count"] = 4
    with pytest.raises(ValueError, match=r"rotor\[0\]\.blade_count"):
        heron.run(case)


@pytest.mark.parametrize("value,found", [(None, "NoneType None"), ({1, 2}, "set {1, 2}"), (b"x", "bytes b'x'")])
def test_a_dict_value_toml_cannot_hold_is_refused_with_its_key_path(value, found):
    case = dict_case()
    case["rotor"][0]["flap"]["cos"][2] = value
    with pytest.raises(ValueError) as raised:
        heron.run(case)
    assert str(raised.value) == (f"<case dict>: rotor[0].flap.cos[2]: expected a TOML value "
                                 f"(bool, int, float, str, list, dict), found {found}")


def test_a_key_that_is_not_a_string_is_refused():
    case = dict_case()
    case[3] = 1
    with pytest.raises(ValueError, match="<case dict>: the case: expected str keys, found the key 3"):
        heron.run(case)


def test_a_missing_case_file_raises_value_error_naming_it(tmp_path):
    cli = heron_cli("run", tmp_path / "no-such.toml", "--csv", tmp_path / "x.csv")
    assert cli.returncode == 2
    with pytest.raises(ValueError) as raised:
        heron.run(tmp_path / "no-such.toml")
    assert f"heron: error: {raised.value}" == cli.stderr.strip()


def test_a_case_of_another_type_raises_type_error():
    with pytest.raises(TypeError):
        heron.run(42)


def test_a_failure_that_is_not_the_inputs_raises_runtime_error(private_tmp):
    # The run's temporary directory replaced by a file (as a full or
    # read-only disk would refuse it): the HDF5 writer cannot create its
    # file. The command line exits 1 for the same failure.
    import os
    import tempfile
    real_mkdtemp = tempfile.mkdtemp

    def not_a_directory(*args, **kwargs):
        path = real_mkdtemp(*args, **kwargs)
        os.rmdir(path)
        open(path, "w").close()
        return path
    tempfile.mkdtemp = not_a_directory
    try:
        with pytest.raises(RuntimeError, match=r"cannot write .*run\.h5"):
            heron.run(GOOD)
    finally:
        tempfile.mkdtemp = real_mkdtemp
    (private_tmp / "file").write_text("")
    cli = heron_cli("run", GOOD, "-o", private_tmp / "file" / "x.h5")
    assert cli.returncode == 1 and "cannot write" in cli.stderr
