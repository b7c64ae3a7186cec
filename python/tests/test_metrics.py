"""heron.metrics against independent references.

- a_weighting: IEC 61672-1:2013 Table 3 (values rounded to 0.1 dB: within
  0.05 dB, and 0.001 dB more for a value on a rounding boundary, as at
  158.5 Hz: -13.34996 dB, printed -13.4), and python-acoustics' convention (acoustics.standards.
  iec_61672_1_2013.weighting_function_decibel_a: eq. E.6 with the rounded pole
  frequencies 20.60, 107.7, 737.9, 12194 Hz of E.4.1 and A_1000 = -2.000 dB,
  written out here; python-acoustics is not a Debian package). HERON uses the
  exact poles 20.598997, 107.65265, 737.86223, 12194.217 Hz: the two differ
  by 0.005 dB at most from 10 Hz to 20 kHz (at 10 Hz), so 0.006 dB.
- iso9613_absorption: ISO 9613-1:1993 Table 1 at the exact mid-band
  frequencies (three significant figures: within 1 %).
- sel: a constant mean square held for T seconds, SEL = L + 10 lg(T / 1 s)
  (exact but for rounding: 1e-9 dB).
- epnl: ICAO Doc 9501 Vol I Table 4-4, the integrated method's example
  (tests/data/etm/), within the table's rounding; closed forms (1e-9).
"""

import math

import numpy
import pytest

import heron.metrics as metrics
from conftest import SOURCE

# IEC 61672-1:2013 Table 3, A-weighting at the exact base-10 mid-band
# frequencies 1000 * 10^(n/10) Hz, n = -20..13 (10 Hz to 20 kHz).
TABLE_3_A = [-70.4, -63.4, -56.7, -50.5, -44.7, -39.4, -34.6, -30.2, -26.2, -22.5, -19.1, -16.1,
             -13.4, -10.9, -8.6, -6.6, -4.8, -3.2, -1.9, -0.8, 0.0, 0.6, 1.0, 1.2, 1.3, 1.2, 1.0,
             0.5, -0.1, -1.1, -2.5, -4.3, -6.6, -9.3]
MID_BANDS = 1000.0 * 10.0 ** (numpy.arange(-20, 14) / 10.0)


def python_acoustics_a(f):
    f1, f2, f3, f4 = 20.60, 107.7, 737.9, 12194.0
    f = numpy.asarray(f)
    return 20.0 * numpy.log10(f4**2 * f**4 / ((f**2 + f1**2) * numpy.sqrt(f**2 + f2**2) *
                                              numpy.sqrt(f**2 + f3**2) * (f**2 + f4**2))) + 2.0


def test_a_weighting_matches_iec_61672_table_3():
    numpy.testing.assert_allclose(metrics.a_weighting(MID_BANDS), TABLE_3_A, atol=0.051, rtol=0)


def test_a_weighting_matches_python_acoustics_convention():
    f = numpy.geomspace(10.0, 20000.0, 500)
    numpy.testing.assert_allclose(metrics.a_weighting(f), python_acoustics_a(f), atol=0.006, rtol=0)


def test_a_weighting_keeps_the_shape_and_does_not_touch_its_input():
    f = MID_BANDS.reshape(2, 17).copy()
    before = f.copy()
    a = metrics.a_weighting(f)
    assert a.shape == (2, 17) and a.dtype == numpy.float64
    numpy.testing.assert_array_equal(f, before)
    numpy.testing.assert_array_equal(metrics.a_weighting(f.tolist()), a)  # a list converts once
    assert metrics.a_weighting(1000.0).shape == ()


ISO_9613_TABLE_1 = [  # deg C, % RH, n (f = 1000 * 10^(n/10) Hz), dB/km
    (20, 70, 0, 4.98), (20, 80, 0, 5.15), (20, 15, 8, 175), (20, 10, 6, 109), (20, 80, 10, 105),
    (20, 80, -13, 0.0501), (15, 70, 6, 26.4), (10, 70, 0, 3.66), (0, 10, 0, 14.0), (-20, 10, -13, 0.589),
    (-20, 70, 0, 11.5),
]


@pytest.mark.parametrize("celsius,humidity,n,db_per_km", ISO_9613_TABLE_1)
def test_iso9613_absorption_matches_the_standards_table(celsius, humidity, n, db_per_km):
    alpha = metrics.iso9613_absorption(1000.0 * 10.0 ** (n / 10.0), celsius, humidity, 101.325)
    assert 1000.0 * float(alpha) == pytest.approx(db_per_km, rel=0.01)


def test_iso9613_absorption_is_the_runs_absorption_for_an_array():
    f = numpy.array([[14.5, 29.0], [58.0, 300.0]])
    alpha = metrics.iso9613_absorption(f, 15.0, 70.0)
    assert alpha.shape == (2, 2)
    assert numpy.all(numpy.diff(alpha.ravel()) > 0)  # grows with frequency here


@pytest.mark.parametrize("args,message", [
    ((1000.0, 70.0, 50.0, 101.325), "iso9613_absorption: temperature_c: expected a temperature from -60 to 60 deg C, found 70"),
    ((1000.0, 20.0, 120.0, 101.325), "iso9613_absorption: humidity: expected a relative humidity from 0 to 100 %, found 120"),
    ((1000.0, 20.0, 50.0, 0.0), "iso9613_absorption: pressure_kpa: expected a pressure above 0 kPa, found 0"),
    ((1000.0, float("nan"), 50.0, 101.325), "iso9613_absorption: temperature_c: expected a temperature from -60 to 60 deg C, found nan"),
])
def test_iso9613_absorption_refuses_air_outside_the_cases_ranges(args, message):
    with pytest.raises(ValueError) as raised:
        metrics.iso9613_absorption(*args)
    assert str(raised.value) == message


def test_sel_of_a_constant_level_is_the_level_plus_ten_lg_its_duration():
    level = 80.0
    ms = (20e-6) ** 2 * 10.0 ** (level / 10.0)
    history = numpy.full(40, ms)
    assert metrics.sel(history, 0.25) == pytest.approx(level + 10.0 * math.log10(10.0), abs=1e-9)
    steps = numpy.full(40, 0.25)
    assert metrics.sel(history, steps) == metrics.sel(history, 0.25)


def test_sel_adds_energy_over_uneven_steps():
    ms = numpy.array([1.0, 4.0, 0.0])  # Pa^2
    dt = numpy.array([0.5, 2.0, 3.0])
    expected = 10.0 * math.log10((1.0 * 0.5 + 4.0 * 2.0) / (20e-6) ** 2)
    assert metrics.sel(ms, dt) == pytest.approx(expected, abs=1e-9)


def test_sel_of_silence_is_minus_infinity():
    assert metrics.sel(numpy.zeros(3), 1.0) == -math.inf


@pytest.mark.parametrize("ms,dt,message", [
    ([1.0, -1.0], 1.0, "sel: mean_square_pa2: expected finite mean squares >= 0 Pa^2, found -1"),
    ([1.0, 1.0], [1.0, 0.0], "sel: dt_s: expected steps > 0 s, found 0"),
    ([1.0, 1.0], [1.0, 1.0, 1.0], "sel: dt_s: expected one step or 2 (one per mean square), found 3"),
    ([[1.0]], 1.0, "sel: mean_square_pa2: expected a 1-D array, found 2 dimensions"),
])
def test_sel_refuses_a_bad_history(ms, dt, message):
    with pytest.raises(ValueError) as raised:
        metrics.sel(ms, dt)
    assert str(raised.value) == message


# ---- PNLT and EPNL (ICAO Annex 16 Vol I Appendix 2) ------------------------
# The tone correction against ICAO Doc 9501, Environmental Technical Manual,
# Vol I (2015), Table 3-7 (a turbofan's spectrum, the aeroplane procedure):
# C_max = 2 dB at 2500 Hz (printed exactly), so PNLT - PNL = 2 to rounding
# (1e-12). A helicopter's 63 Hz tone 10 dB above a flat 60 dB spectrum:
# F = 10 dB below 500 Hz gives C = F/6 (Annex 16 App 2 Table A2-2), and the
# aeroplane's search (from 80 Hz) does not see it. EPNL against closed
# forms (1e-9 dB): a constant level over 10 s is that level; records of 1,
# 2 and 1 s at 90, 100, 90 TPNdB give 10 lg((1e9 + 2e10 + 1e9) / 10).
ETM_TABLE_3_7 = [0, 0, 70, 62, 70, 80, 82, 83, 76, 80, 80, 79, 78, 80, 78, 76, 79, 85, 79, 78, 71, 60, 54, 45]


def test_pnlt_of_the_etm_spectrum_adds_its_two_decibel_tone_correction():
    pnl, c_max, tone_corrected = metrics.pnlt(ETM_TABLE_3_7, aircraft="aeroplane", full=True)
    assert float(c_max) == pytest.approx(2.0, abs=1e-12)
    assert float(tone_corrected) == pytest.approx(float(pnl) + 2.0, abs=1e-12)
    assert metrics.pnlt(ETM_TABLE_3_7, aircraft="aeroplane") == tone_corrected


def test_pnlt_of_a_63_hz_tone_is_corrected_for_a_helicopter_only():
    spectra = numpy.full((2, 3, 24), 60.0)
    spectra[..., 1] = 70.0  # 63 Hz
    pnl, c_max, tone_corrected = metrics.pnlt(spectra, full=True)
    assert tone_corrected.shape == (2, 3)
    numpy.testing.assert_allclose(c_max, 10.0 / 6.0, atol=1e-12)
    _, c_aeroplane, _ = metrics.pnlt(spectra, aircraft="aeroplane", full=True)
    numpy.testing.assert_array_equal(c_aeroplane, 0.0)


def test_epnl_of_a_constant_level_for_ten_seconds_is_that_level():
    e = metrics.epnl(numpy.full(20, 90.0))
    assert e["epnl_db"] == pytest.approx(90.0, abs=1e-9)
    assert e["clipped"] is True


def test_epnl_of_the_integrated_method_weighs_records_by_their_durations():
    e = metrics.epnl([70, 90, 100, 90, 70], dt_s=[1, 1, 2, 1, 1])
    assert e["epnl_db"] == pytest.approx(10.0 * math.log10((1e9 + 2e10 + 1e9) / 10.0), abs=1e-9)
    assert (e["first_record"], e["max_record"], e["last_record"]) == (1, 2, 3)


def test_epnl_of_the_etm_integrated_example_is_its_epnl_over_records_4_to_28():
    # ICAO Doc 9501 Vol I Table 4-4 (tests/data/etm/README.md): EPNL 92.619
    # EPNdB over records 4..28 (counted from 1), PNLTM 97.40; the table's
    # rounding is the tolerance.
    table = numpy.loadtxt(SOURCE / "tests/data/etm/table-4-4.csv", delimiter=",", skiprows=1)
    e = metrics.epnl(table[:, 0], dt_s=table[:, 1])
    assert e["epnl_db"] == pytest.approx(92.619, abs=5e-4)
    assert e["pnltm_db"] == pytest.approx(97.40, abs=5e-3)
    assert (e["first_record"], e["last_record"]) == (3, 27)


def test_epnl_band_sharing_adds_the_mean_correction_within_one_second():
    pnlt = [80, 85, 90, 95, 100, 95, 90, 85, 80]
    e = metrics.epnl(pnlt, 0.5, c_max_db=[0, 0, 3, 3, 1, 3, 3, 0, 0])
    assert e["band_sharing_db"] == pytest.approx(1.6, abs=1e-12)  # mean C of records 2..6, 2.6, less 1
    assert e["epnl_db"] == pytest.approx(metrics.epnl(pnlt)["epnl_db"] + 1.6, abs=1e-9)


@pytest.mark.parametrize("call,message", [
    (lambda: metrics.pnlt(numpy.zeros(23)), "pnlt: bands: expected an array whose last dimension is the 24 "
                                            "one-third-octave bands 50 Hz to 10 kHz, found a last dimension of 23"),
    (lambda: metrics.pnlt(numpy.zeros(24), aircraft="jet"), 'pnlt: aircraft: expected "helicopter"'),
    (lambda: metrics.pnlt(numpy.full(24, numpy.nan)), "pnlt: bands: expected levels in dB"),
    (lambda: metrics.epnl([90.0, 91.0], [0.5, 0.5, 0.5]), "epnl: dt_s: expected one duration or 2"),
    (lambda: metrics.epnl([90.0, 91.0], 0.0), "epnl: dt_s: expected durations > 0 s, found 0"),
    (lambda: metrics.epnl([90.0, 91.0], 0.5, [1.0]), "epnl: c_max_db: expected 2 tone corrections"),
    (lambda: metrics.epnl([-math.inf, -math.inf]), "epnl: EPNL: no record has a perceived noise level"),
])
def test_the_certification_metrics_refuse_bad_arguments(call, message):
    with pytest.raises(ValueError) as raised:
        call()
    assert str(raised.value).startswith(message)
