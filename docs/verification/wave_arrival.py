"""The wave-speed measurement of in.wave's probe file, shared by report.py
(section 3) and lattice/report.py (section 13): the half-amplitude arrival
of the step's front at the probe rows 30 and 90 spacings from the loaded
row, and the speed between them, against the plane-stress bar's
c = sqrt(E / (rho (1 - nu^2))) with nu = 1/3."""
import math

E, RHO, DX, TRACTION = 8.58e9, 2550.0, 0.5e-3, 1e6


def classical_speed():
    return math.sqrt(E / (RHO * (1 - 1 / 9.0)))


def arrivals(path):
    """(t1, t2, measured speed) from the probe file at path"""
    rows = [list(map(float, l.split())) for l in open(path) if not l.startswith('#')]
    vinc = TRACTION / (RHO * classical_speed())

    def arrival(col):
        for a, b in zip(rows, rows[1:]):
            if a[col] < 0.5 * vinc <= b[col]:
                return a[0] + (b[0] - a[0]) * (0.5 * vinc - a[col]) / (b[col] - a[col])

    t1, t2 = arrival(1), arrival(2)
    return t1, t2, 60 * DX / (t2 - t1)
