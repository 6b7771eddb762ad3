#!/usr/bin/python3
"""Timeline figure of one run folder (like the paper's Figs. 4-6): position error over time,
features over time, a detection timeline (true fault windows shaded, estimator events as
marks) and the motion statistics against their thresholds.

Usage: tools/plot_run.py RUN_DIR [--out FILE.png]
Reads trajectory.tum, groundtruth.tum, baseline_*.tum, events.jsonl, faults.jsonl,
estimator.effective.json and results.json (for the alignment mode); writes
RUN_DIR/plots/timeline.png (atomically). Needs python3-numpy and python3-matplotlib (Debian).
"""
import argparse
import json
import os
import sys

import numpy as np

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_tum(path):
    rows = [l.split() for l in open(path) if l.strip() and not l.startswith("#")]
    a = np.array(rows, dtype=float).reshape(-1, 8)
    return a[:, 0], a[:, 1:4]


def read_jsonl(path):
    if not os.path.exists(path):
        return []
    return [json.loads(l) for l in open(path) if l.strip()]


def align(est, gt, mode):
    """Least-squares rigid (se3) or similarity (sim3) alignment of est onto gt (Umeyama)."""
    if mode == "none" or len(est) < 3:
        return est
    mu_e, mu_g = est.mean(0), gt.mean(0)
    e, g = est - mu_e, gt - mu_g
    u, d, vt = np.linalg.svd(g.T @ e / len(est))
    s = np.eye(3)
    if np.linalg.det(u) * np.linalg.det(vt) < 0:
        s[2, 2] = -1
    r = u @ s @ vt
    c = (d * np.diag(s)).sum() / e.var(0).sum() if mode == "sim3" else 1.0
    return (c * (r @ e.T)).T + mu_g


def error_over_time(t_est, p_est, t_gt, p_gt, mode):
    idx = np.clip(np.searchsorted(t_gt, t_est), 0, len(t_gt) - 1)
    prev = np.clip(idx - 1, 0, len(t_gt) - 1)
    idx = np.where(np.abs(t_gt[prev] - t_est) < np.abs(t_gt[idx] - t_est), prev, idx)
    ok = np.abs(t_gt[idx] - t_est) < 0.02
    if ok.sum() < 3:
        return np.array([]), np.array([])
    gt = p_gt[idx[ok]]
    al = align(p_est[ok], gt, "se3" if mode == "posyaw" else mode)
    return t_est[ok], np.linalg.norm(al - gt, axis=1)


def panel_error(ax, run, mode):
    t_gt, p_gt = read_tum(os.path.join(run, "groundtruth.tum"))
    t, e = error_over_time(*read_tum(os.path.join(run, "trajectory.tum")), t_gt, p_gt, mode)
    ax.plot(t, e, label="estimator", lw=1.8, color="C0")
    for k, f in enumerate(sorted(x for x in os.listdir(run) if x.startswith("baseline_") and x.endswith(".tum"))):
        tb, eb = error_over_time(*read_tum(os.path.join(run, f)), t_gt, p_gt, mode)
        ax.plot(tb, eb, label=f[9:-4], lw=1.0, color=f"C{k + 1}")
    ax.set_ylabel("position error [m]")
    ax.legend(loc="upper left", fontsize=7, ncol=3)


def panel_features(ax, events):
    f = [e for e in events if e["type"] == "features"]
    if not f:
        ax.text(0.5, 0.5, "no feature events", ha="center", transform=ax.transAxes)
        return
    t = [e["t"] for e in f]
    for key, label in [("tracked", "tracked"), ("new", "new"), ("rejected_flowback", "rejected: flow-back"),
                       ("rejected_ransac", "rejected: RANSAC"), ("rejected_dynamic", "rejected: moving consistency"),
                       ("depth_validated", "depth validated")]:
        if key in f[0]:
            ax.plot(t, [e.get(key, 0) for e in f], label=label, lw=1.0)
    ax.set_ylabel("features")
    ax.legend(loc="upper left", fontsize=7, ncol=3)


def panel_detections(ax, events, faults):
    rows = {}
    for k, fl in enumerate(faults):
        ax.axvspan(fl["start"], fl["end"], color=f"C{k % 10}", alpha=0.15, lw=0)
        ax.text(fl["start"], 1.02, fl["type"], transform=ax.get_xaxis_transform(), fontsize=7, va="bottom")
    kinds = [t for t in ["wheel_anomaly", "stationary", "gnss_lowspeed", "gnss_degraded", "reset", "initialized"]]
    for y, kind in enumerate(kinds):
        rows[kind] = y
    still = [e["t"] for e in events if e["type"] == "motion" and e.get("stationary", False)]
    has_motion = any(e["type"] == "motion" for e in events)
    if still:
        ax.plot(still, [rows["stationary"]] * len(still), "|", color="C2", ms=8, ls="none")
    if not has_motion:  # older runs: intervals from stationary_start / stationary_end
        t0 = None
        for e in events:
            if e["type"] == "stationary_start":
                t0 = e["t"]
            elif e["type"] == "stationary_end" and t0 is not None:
                ax.plot([t0, e["t"]], [rows["stationary"]] * 2, color="C2", lw=4)
                t0 = None
        if t0 is not None:
            ax.plot([t0, events[-1]["t"]], [rows["stationary"]] * 2, color="C2", lw=4)
    anomalies = [e["t"] for e in events if e["type"] == "wheel_anomaly"]
    if anomalies:
        ax.plot(anomalies, [rows["wheel_anomaly"]] * len(anomalies), "|", color="C3", ms=8, ls="none")
    for marker, pick in [("o", lambda ty: not ty.endswith("_end")), ("v", lambda ty: ty.endswith("_end"))]:
        xs, ys = [], []
        for e in events:
            ty = e["type"]
            base = ty.replace("_start", "").replace("_end", "")
            if base in rows and base not in ("stationary", "wheel_anomaly") and pick(ty):
                xs.append(e["t"])
                ys.append(rows[base])
        if xs:
            ax.plot(xs, ys, marker, color="C4", ms=5, ls="none")
    ax.set_yticks(range(len(kinds)))
    ax.set_yticklabels(kinds, fontsize=7)
    ax.set_ylim(-0.7, len(kinds) - 0.3)


def panel_motion(ax, events, opt):
    m = [e for e in events if e["type"] == "motion"]
    if not m:
        ax.text(0.5, 0.5, "no motion events", ha="center", transform=ax.transAxes)
        return
    t = np.array([e["t"] for e in m])
    series = [("glrt", "zupt_glrt_threshold", "GLRT"), ("wheel_m", "zupt_wheel_disp_m", "wheel disp. [m]"),
              ("parallax_px", "zupt_parallax_px", "parallax [px]"), ("value", "wheel_anomaly_m", "IMU-wheel diff [m]")]
    for k, (key, thr, label) in enumerate(series):
        v = np.array([e.get(key, np.nan) if isinstance(e.get(key), (int, float)) else np.nan for e in m])
        if np.all(np.isnan(v)):
            continue
        scale = opt.get(thr) or np.nanmax(np.abs(v)) or 1.0
        ax.plot(t, v / scale, lw=1.0, color=f"C{k}", label=f"{label} / threshold {scale:g}")
    ax.axhline(1.0, color="k", ls="--", lw=0.8)
    ax.set_yscale("symlog", linthresh=0.1)
    ax.set_ylim(bottom=0)
    ax.set_ylabel("statistic / threshold")
    ax.legend(loc="upper left", fontsize=7, ncol=2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run_dir")
    ap.add_argument("--out")
    ap.add_argument("--align", choices=["se3", "sim3", "posyaw", "none"], help="default: results.json, else se3")
    ap.add_argument("--title")
    a = ap.parse_args()
    run = a.run_dir
    for need in ["trajectory.tum", "groundtruth.tum", "events.jsonl"]:
        if not os.path.exists(os.path.join(run, need)):
            sys.exit(f"plot_run.py: {run}: missing {need} (not a run folder?)")
    events = read_jsonl(os.path.join(run, "events.jsonl"))
    faults = read_jsonl(os.path.join(run, "faults.jsonl"))
    opt_path = os.path.join(run, "estimator.effective.json")
    opt = json.load(open(opt_path)) if os.path.exists(opt_path) else {}
    mode = "se3"
    res_path = os.path.join(run, "results.json")
    if os.path.exists(res_path):
        res = json.load(open(res_path))
        mode = res.get("metrics", {}).get("align", mode)
        title = f"{res.get('scenario', os.path.basename(run))} (seed {res.get('seed', '?')})"
    else:
        title = os.path.basename(run)
    mode = a.align or mode
    title = a.title or title
    fig, axes = plt.subplots(4, 1, figsize=(10, 11), sharex=True,
                             gridspec_kw={"height_ratios": [3, 2, 1.6, 2.4]})
    panel_error(axes[0], run, mode)
    panel_features(axes[1], events)
    panel_detections(axes[2], events, faults)
    panel_motion(axes[3], events, opt)
    axes[-1].set_xlabel("t [s]")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    out = a.out or os.path.join(run, "plots", "timeline.png")
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=90)
    os.replace(tmp, out)


if __name__ == "__main__":
    main()
