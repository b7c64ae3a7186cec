"""heron.run's Datasets are those of the file `heron run -o` writes.

Exact identity (xarray.testing.assert_identical: names, dimensions,
coordinates, values, attributes), no tolerance: the run writes that file
with the same sink and the Datasets are read from it; only the deflate level
(an encoding, not a value) differs from the command line's default.
"""

import tomllib

import pytest
import xarray
import xarray.testing

import heron
from conftest import SOURCE

CASES = [
    # (case, heron.run options, the same as heron run flags)
    ("configs/h34-level-flight.toml", {}, []),
    ("configs/h34-footprint.toml", {"harmonics": 4}, ["--harmonics", "4"]),
    ("configs/h34-footprint-thickness.toml", {"terms": "loading,thickness", "threads": 1},
     ["--terms", "loading,thickness", "--threads", "1"]),
    ("configs/h34-sphere.toml", {}, []),
    ("configs/h151.deck", {"mode": "heron1", "as_printed": True}, ["--mode", "heron1", "--as-printed"]),
    ("configs/h34-footprint-grass.toml", {"free_field": True, "harmonics": 3}, ["--free-field", "--harmonics", "3"]),
    # Blade rotors: the loads stage trims them first, as heron run does.
    ("configs/h34-trimmed.toml", {"harmonics": 4}, ["--harmonics", "4"]),
    ("tests/data/loads/flight-three-climbs.toml", {"harmonics": 4}, ["--harmonics", "4"]),
    ("tests/data/loads/leg-blade.toml", {"harmonics": 4}, ["--harmonics", "4"]),
    # Flyovers: K given, and K settled as without --harmonics.
    ("tests/data/flyover/h34-flyover-small.toml", {"harmonics": 10}, ["--harmonics", "10"]),
    ("tests/data/flyover/h34-flyover-small.toml", {}, []),
    ("tests/data/flyover/h34-legs-small.toml", {"harmonics": 6}, ["--harmonics", "6"]),
    ("tests/data/flyover/h34-flyover-small.toml", {"harmonics": 10, "aeroplane": True},
     ["--harmonics", "10", "--aeroplane"]),
]


def file_groups(path):
    with xarray.open_dataset(path) as root:
        return root.attrs["observer_sets"].split(",")


def assert_same_as_file(datasets, path):
    groups = file_groups(path)
    assert list(datasets) == groups
    for name in groups:
        with xarray.open_dataset(path, group=name) as expected:
            xarray.testing.assert_identical(datasets[name], expected)


@pytest.mark.parametrize("case,options,flags", CASES, ids=[f"{c[0]}{c[2]}" for c in CASES])
def test_datasets_are_the_groups_of_the_command_lines_file(case, options, flags, cli_file):
    datasets = heron.run(SOURCE / case, **options)
    assert_same_as_file(datasets, cli_file(SOURCE / case, *flags))


def test_an_unconverged_run_warns_and_returns_the_files_datasets(cli_file):
    # 64 samples per revolution do not settle the grass map's levels: the
    # command line writes its file and exits 3.
    case = SOURCE / "configs/h34-footprint-grass.toml"
    with pytest.warns(heron.ConvergenceWarning, match="NOT CONVERGED"):
        datasets = heron.run(case, harmonics=3, samples=64)
    assert_same_as_file(datasets, cli_file(case, "--harmonics", "3", "--samples", "64", status=3))


def test_flyover_datasets_hold_the_exposure_metrics():
    datasets = heron.run(SOURCE / "tests/data/flyover/h34-flyover-small.toml", harmonics=10)
    for ds in datasets.values():
        for name in ("sel_a", "sel_z", "lasmax", "lafmax", "t_lasmax", "duration_10db"):
            assert name in ds.data_vars, name


def test_a_case_given_as_a_dict_runs_as_its_file(cli_file):
    path = SOURCE / "configs/h34-footprint.toml"
    with open(path, "rb") as f:
        case = tomllib.load(f)
    datasets = heron.run(case, harmonics=3)
    assert_same_as_file(datasets, cli_file(path, "--harmonics", "3"))


def test_a_flyover_dict_runs_as_its_file(cli_file):
    path = SOURCE / "tests/data/flyover/h34-flyover-small.toml"
    with open(path, "rb") as f:
        case = tomllib.load(f)
    assert_same_as_file(heron.run(case, harmonics=5), cli_file(path, "--harmonics", "5"))


def test_numpy_values_in_a_dict_are_their_python_values(cli_file):
    import numpy
    path = SOURCE / "configs/h34-level-flight.toml"
    with open(path, "rb") as f:
        case = tomllib.load(f)
    rotor = case["rotor"][0]
    rotor["flap"]["cos"] = numpy.array(rotor["flap"]["cos"])
    rotor["blades"] = numpy.int64(rotor["blades"])
    rotor["rpm"] = numpy.float64(rotor["rpm"])
    assert_same_as_file(heron.run(case), cli_file(path))


def test_case_to_toml_reads_back_as_the_dict():
    with open(SOURCE / "configs/h34-footprint.toml", "rb") as f:
        case = tomllib.load(f)
    assert tomllib.loads(heron.case_to_toml(case)) == case


def test_version_is_the_programs():
    from conftest import heron_cli
    assert heron_cli("--version").stdout.strip() == f"heron {heron.__version__}"


def test_nothing_is_left_in_the_temporary_directory(private_tmp):
    heron.run(SOURCE / "configs/h34-level-flight.toml")
    assert list(private_tmp.iterdir()) == []


def test_progress_hears_every_block():
    calls = []
    datasets = heron.run(SOURCE / "configs/h34-footprint.toml", harmonics=2,
                         progress=lambda done, total: calls.append((done, total)))
    total = sum(ds["oaspl"].size for ds in datasets.values())  # one level per observer
    assert calls[-1] == (total, total)
    assert [c[0] for c in calls] == sorted(c[0] for c in calls)
    assert len(calls) > 1


def test_a_dict_with_a_crs_of_the_gis_module_runs_as_its_toml_text(cli_file, tmp_path):
    # Lambert-93 is not a built-in UTM zone: the GIS module (beside the
    # extension) gives its WKT.
    with open(SOURCE / "configs/h34-footprint.toml", "rb") as f:
        case = tomllib.load(f)
    case["georeference"] = {"epsg": 2154, "origin": [700000.0, 6600000.0]}
    written = tmp_path / "lambert93.toml"
    written.write_text(heron.case_to_toml(case))
    datasets = heron.run(case, harmonics=2)
    assert "Lambert-93" in datasets["ground"].crs.attrs["crs_wkt"]
    assert_same_as_file(datasets, cli_file(written, "--harmonics", "2"))


def test_the_cases_warnings_are_user_warnings():
    # A relative humidity of 0.5 is read in % (nearly dry air): the reader
    # warns, as the command line prints "heron: warning: ...".
    with open(SOURCE / "configs/h34-level-flight.toml", "rb") as f:
        case = tomllib.load(f)
    case.setdefault("atmosphere", {}).update({"temperature": 15.0, "relative_humidity": 0.5})
    with pytest.warns(UserWarning, match=r"atmosphere\.relative_humidity = 0\.5 is read in %"):
        heron.run(case, harmonics=2)
