"""Reading LAMMPS logs for bench.sh: the last run's time per step."""
import re
import statistics

LOOP = re.compile(r'Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps with (\d+) atoms')


def per_step(path):
    """(seconds per step, atoms) of the last run in a log file."""
    t, n, atoms = LOOP.findall(open(path).read())[-1]
    return float(t) / int(n), int(atoms)


def ms(values):
    """'median [min, max]' of times in seconds, printed in ms."""
    return '%.2f [%.2f, %.2f]' % (statistics.median(values) * 1e3, min(values) * 1e3,
                                  max(values) * 1e3)
