"""Reference values for tests/unit/reflection_test.cpp: the Delany-Bazley
admittance and the Chien-Soroka spherical-wave reflection coefficient,
evaluated apart from HERON with scipy.special.wofz (the Faddeeva
function; Debian python3-scipy), for a few (f, sigma, R2, cos theta). The
formulas are transcribed from the same source as HERON's, so only the
Faddeeva function is independent here; the phase of Q is checked against the
exact field in tests/physics/impedance_ground_exact_test.cpp.

    /usr/bin/python3 tests/unit/reflection_reference.py

prints the C++ table that the test holds. Time convention e^{-i omega t}.
"""
import cmath
import math

from scipy.special import wofz

C0 = 340.0
CASES = [  # f (Hz), sigma (kPa s/m^2), R2 (m), cos(theta)
    (14.5, 200.0, 150.0, 0.45),
    (58.0, 200.0, 300.0, 0.20),
    (145.0, 300.0, 80.0, 0.80),
    (300.0, 30.0, 500.0, 0.05),
    (1000.0, 20000.0, 50.0, 0.60),
    (72.0, 1000.0, 1200.0, 0.02),
]


def beta(f, sigma):
    x = f / sigma
    return 1.0 / complex(1.0 + 9.08 * x ** -0.75, 11.9 * x ** -0.73)


def q(f, sigma, r2, cos_theta):
    b = beta(f, sigma)
    k = 2.0 * math.pi * f / C0
    rp = (cos_theta - b) / (cos_theta + b)
    w = cmath.sqrt(1j * k * r2 / (2.0 * (1.0 + b * cos_theta))) * (cos_theta + b)
    big_f = 1.0 + 1j * math.sqrt(math.pi) * w * wofz(w)
    return rp + (1.0 - rp) * big_f


for f, sigma, r2, ct in CASES:
    b, value = beta(f, sigma), q(f, sigma, r2, ct)
    print(f"    {{{f!r}, {sigma!r}, {r2!r}, {ct!r}, {{{b.real:.15e}, {b.imag:.15e}}}, "
          f"{{{value.real:.15e}, {value.imag:.15e}}}}},")
