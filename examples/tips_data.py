"""Shared readers of the scenes' outputs (imported by s1_table.py, s3_table.py)."""
import glob


def load(path):
    """rows of numbers of a *_tips.dat history (comment lines skipped)"""
    return [[float(v) for v in line.split()] for line in open(path)
            if line.strip() and not line.startswith('#')]


def timings():
    """{run name: 'seconds (ranks)'} from the run scripts' timings_np*.txt"""
    out = {}
    for tf in glob.glob('timings_np*.txt'):
        ranks = tf[len('timings_np'):-4]
        for line in open(tf):
            words = line.split()
            out[' '.join(words[:-1])] = '%s (%s)' % (words[-1], ranks)
    return out
