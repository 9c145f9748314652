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


def paired_table(out, reps, cases, title):
    """Medians of interleaved variants: cases = [(prefix, label), ...], the
    logs out/prefix.rep for rep = 1..reps; each variant's median time per
    step, and the median of its paired ratios against the first."""
    base = [per_step('%s/%s.%d' % (out, cases[0][0], r))[0] for r in range(1, reps + 1)]
    print(title)
    for prefix, label in cases:
        t = [per_step('%s/%s.%d' % (out, prefix, r))[0] for r in range(1, reps + 1)]
        ratio = statistics.median([a / b for a, b in zip(t, base)])
        print('  %-40s %8.3f ms per step   %6.3f x the first' % (label, statistics.median(t) * 1e3,
                                                                 ratio))
