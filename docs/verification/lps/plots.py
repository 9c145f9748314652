"""The bond-based against the state-based model on S1 and S4, from the runs
of run.sh in WORK: prints the markdown table (run.sh also writes it to
WORK/table.md) and draws FIG, the S1 crack front and the S4 platen load
against time.
usage: plots.py WORK FIG.png"""
import os
import re
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

work, fig_path = sys.argv[1], sys.argv[2]
NOTCH = 50e-3                 # the notch tip, x (m)
LEAVE = 50.5e-3               # the crack has left the notch beyond this x
FIT = (55e-3, 85e-3)          # the front's range of the speed fit (m)
S1 = (("s1_longmaxi", "longmaxi", "bond-based", 8.5),
      ("s1_longmaxi_nu", "longmaxi_nu (nu 0.2)", "state-based", 8.5),
      ("s1_glass_4MPa", "glass", "bond-based", 4.0),
      ("s1_glass_nu_4MPa", "glass_nu (nu 0.22)", "state-based", 4.0))
ANGLES = (0, 30, 60, 90)


def table(path):
    return np.array([list(map(float, l.split())) for l in open(path)
                     if l.strip() and not l.startswith("#")])


def log(name):
    return open(os.path.join(work, "log." + name)).read()


def loop_time(name):
    """the main run's loop time (the last 'Loop time of' of the log), s"""
    return float(re.findall(r"Loop time of (\S+)", log(name))[-1])


def s1_row(name):
    t = table(os.path.join(work, name + "_tips.dat"))
    time, x = t[:, 0], t[:, 3]
    out = dict(tips=t, loop=loop_time(name))
    left = np.nonzero(x > LEAVE)[0]
    out["leave"] = "%.2f" % (time[left[0]] * 1e6) if len(left) else "never"
    sel = (x > FIT[0]) & (x < FIT[1])
    if sel.sum() >= 2:
        v = np.polyfit(time[sel], x[sel], 1)[0]
        out["speed"] = "%.0f" % v
        if x.max() < FIT[1]:
            out["speed"] += " (never reaches 85 mm: fit to its farthest, %.1f mm)" % (x.max() * 1e3)
    else:
        out["speed"] = "- (front never past %.0f mm)" % (FIT[0] * 1e3)
    b = float(re.search(r"first branching at (\S+) s", log(name)).group(1))
    out["branch"] = "%.2f" % (b * 1e6) if b >= 0 else "none"
    out["front"], out["broken"], out["diss"] = x[-1] * 1e3, int(t[-1, 6]), t[-1, 7]
    return out


def s4_row(name):
    t = table(os.path.join(work, name + "_load.dat"))
    k = int(np.argmax(t[:, 1]))
    return dict(load=t, P=t[k, 1], sig=t[k, 2] * 1e-6, t=t[k, 0] * 1e6, loop=loop_time(name),
                broken=int(t[-1, 3]), end=t[-1, 0] * 1e6)


s1 = {name: s1_row(name) for name, *_ in S1}
print("### S1, notched plate, dx = 0.5 mm, m = 4, t = 0 to 60 us")
print()
print("| run | material | model | load (MPa) | crack leaves the notch (us) | speed, front 55 to 85 mm (m/s) "
      "| first branching (us) | front at the end (mm) | broken bonds | dissipated (J/m) | loop time (s) |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
for name, mat, model, load in S1:
    r = s1[name]
    print("| %s | %s | %s | %.1f | %s | %s | %s | %.1f | %d | %.2f | %.2f |" % (
        name, mat, model, load, r["leave"], r["speed"], r["branch"], r["front"], r["broken"], r["diss"],
        r["loop"]))
print()

runs4 = [("s4_theta%d" % a, "%d" % a) for a in ANGLES] + [("s4_noplanes", "no planes")]
s4 = {}
for name, _ in runs4:
    for sfx in ("", "_nu"):
        s4[name + sfx] = s4_row(name + sfx)
print("### S4, Brazilian disc, D = 50 mm, h = dx = 0.5 mm, m = 4, platens at 1 m/s each")
print()
print("| run | bedding theta (deg) | model | peak load P (N) | 2P/(pi D h) (MPa) | peak at (us) "
      "| state / bond peak | broken bonds at the end | end (us) | loop time (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name, th in runs4:
    for sfx, model in (("", "bond-based"), ("_nu", "state-based, nu 0.2")):
        r = s4[name + sfx]
        ratio = "%.3f" % (r["P"] / s4[name]["P"]) if sfx else ""
        print("| %s | %s | %s | %.1f | %.2f | %.1f | %s | %d | %.1f | %.2f |" % (
            name + sfx, th, model, r["P"], r["sig"], r["t"], ratio, r["broken"], r["end"], r["loop"]))
print()

fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.4))
colours = {"longmaxi": "tab:blue", "glass": "tab:red"}
for name, mat, model, load in S1:
    t = s1[name]["tips"]
    on = t[:, 3] > 0           # xfront is 0 until the first bond breaks
    c = colours[mat.split("_")[0].split()[0]]
    a1.plot(t[on, 0] * 1e6, t[on, 3] * 1e3, "-" if model == "bond-based" else "--", color=c,
            label="%s, %g MPa, %s" % (mat, load, model))
a1.axhline(NOTCH * 1e3, color="0.5", lw=0.8, ls=":", label="notch tip (50 mm)")
a1.axhspan(FIT[0] * 1e3, FIT[1] * 1e3, color="0.9", zorder=0, label="speed fit range (55 to 85 mm)")
a1.set_xlim(0, 60)
a1.set_ylim(25, 103)
a1.set_xlabel("time (us)")
a1.set_ylabel("crack front x (mm)")
a1.set_title("S1: crack front, dx = 0.5 mm, m = 4")
a1.legend(fontsize=8, loc="lower right")
for name, c in (("s4_theta0", "tab:blue"), ("s4_theta90", "tab:red")):
    for sfx, ls, model in (("", "-", "bond-based"), ("_nu", "--", "state-based, nu 0.2")):
        t = s4[name + sfx]["load"]
        a2.plot(t[:, 0] * 1e6, t[:, 1], ls, color=c,
                label="theta = %s deg, %s" % (name[len("s4_theta"):], model))
a2.set_xlabel("time (us)")
a2.set_ylabel("platen load P (N)")
a2.set_xlim(left=0)
a2.set_ylim(bottom=0)
a2.set_title("S4: load on the platens (h = 0.5 mm), until split")
a2.legend(fontsize=8, loc="upper left")
fig.tight_layout()
fig.savefig(fig_path, dpi=150)
