"""report.md (tables laid out like the paper's), plots and results.json from an evaluation."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from gesticulate.evaluation.evaluate import STREAMING
from gesticulate.generation.defaults import (STREAM_COMMAND, STREAM_DISTILLED_FACE, STREAM_GROW, STREAM_HOP,
                                             STREAM_STEPS, STREAM_WINDOW)
from gesticulate.io import atomic_write_text
from gesticulate.timebase import FPS, SAMPLE_RATE

TABLE1 = ("FD_g", "FD_k", "Div_g", "Div_k", "Div_sample")
TABLE2 = ("horizontal", "vertical", "mesh_l2")


def _cell(entry: dict | None, key: str) -> str:
    if entry is None or key not in entry or not np.isfinite(entry[key]["mean"]):
        return "—"
    m, s = entry[key]["mean"], entry[key]["std"]
    return f"{m:.4g} ± {s:.2g}" if s > 0 else f"{m:.4g}"


def _table(rows: dict[str, dict], columns: tuple[str, ...]) -> list[str]:
    lines = ["| method | " + " | ".join(columns) + " |", "|---|" + "---:|" * len(columns)]
    lines += [f"| {name} | " + " | ".join(_cell(row, c) for c in columns) + " |" for name, row in rows.items()]
    return lines


def plot(result: dict, out: Path) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = []
    for part in ("body", "face"):
        rows = {k: v for k, v in result["table1"][part].items()}
        fig, ax = plt.subplots(1, 2, figsize=(10, 0.8 + 0.35 * len(rows)), sharey=True)
        for axis, key in zip(ax, ("FD_g", "Div_sample")):
            axis.barh(list(rows), [r[key]["mean"] for r in rows.values()], xerr=[r[key]["std"] for r in rows.values()])
            axis.set_title(f"{part}: {key}")
        ax[0].invert_yaxis()  # the tables' order, top to bottom
        fig.tight_layout()
        fig.savefig(out / f"fd_vs_diversity_{part}.png", dpi=110)
        plt.close(fig)
        names.append(f"fd_vs_diversity_{part}.png")
    f7 = result["figure7"]
    fig, (wave, dist) = plt.subplots(2, 1, figsize=(9, 4), sharex=True, gridspec_kw={"height_ratios": [1, 2]})
    t_audio = np.arange(len(f7["audio"])) * 160 / SAMPLE_RATE
    wave.plot(t_audio, f7["audio"], color="goldenrod", lw=0.5)
    wave.set_ylabel("self audio")
    for key in (k for k in f7 if k != "audio"):
        dist.plot(np.arange(len(f7[key])) / 30, f7[key], label=key)
    dist.set_xlabel("seconds")
    dist.set_ylabel("distance to mean pose")
    dist.legend()
    fig.tight_layout()
    fig.savefig(out / "figure7.png", dpi=110)
    plt.close(fig)
    return names + ["figure7.png"]


def write_report(result: dict, out: str | Path, command: str) -> Path:
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "results.json", json.dumps(result, indent=1) + "\n")
    images = plot(result, out)
    lines = [
        "# Evaluation report", "", f"Made with `{command}`.", "",
        f"{result['chunks']} test chunks of 20 s ({result['seconds']:.0f} s from {result['test_scenes']} test scenes"
        + (f"; chunks per person: {', '.join(f'{p} {n}' for p, n in result['people'].items())}, each generated as that "
           "person and compared with their own ground truth, Random and KNN from their own training scenes"
           if result.get("people") else "")
        + f"), {result['samples']} samples each, {result['repeats']} repeat(s) "
        "(mean ± standard deviation over repeats). Raw rig space: 315-d pose vectors, 52 ARKit coefficients."
        + (f" The test set's SHA-256 (its audio and every take): {result['test_set_sha256'][:16]}..."
           if "test_set_sha256" in result else ""),
        "'GT (other takes)': the ground truth's other takes of the same audio against take 0: the floor of FD and "
        "the ceiling of Div_sample. 'Ours (GT guide poses)': the body model driven by the ground truth's own "
        "poses at 1 fps (a perfect guide transformer; not a method, a diagnostic of the guide stage)."
        + (f" 'Ours (streaming)': the full model as live streaming runs it, in {STREAM_WINDOW // FPS} s windows every "
           f"{STREAM_HOP // FPS} s" + (" growing from the chunk's first second (a conversation's start, streamed live)"
                                       if STREAM_GROW else "")
           + f", the body at {STREAM_STEPS} solver steps" + (", the face distilled" if STREAM_DISTILLED_FACE else "")
           + f" (`{STREAM_COMMAND}`), which a stream reproduces exactly."
           if STREAMING in result["table1"]["body"] else ""),
        *([f"Not trained, so not in the tables: {', '.join(result['ablations_missing'])} "
           "(`gesticulate train body|face --ablation ...`)."] if result.get("ablations_missing") else []), "",
        "## Table 1: body", "", *_table(result["table1"]["body"], TABLE1), "",
        "## Table 1: face", "", *_table(result["table1"]["face"], TABLE1), "",
        "## Table 2: lips (errors in mm^2)", "", *_table(result["table2"], TABLE2), "",
        "## Behaviour", "",
        "listener/speaker: motion while only the partner speaks over motion while the self speaks; "
        "beat: beat consistency of motion speed minima with the self's onsets; keyframe speed peak: joint speed "
        "folded over the 1 fps guide-pose period, its peak over its minimum (a body that holds each keyframe and "
        "jumps between them peaks high; 1 = no keyframe rhythm); keyframe step: mean distance (m) the joints travel "
        "from one 1 fps keyframe to the next (VQ-only: between consecutive sampled guide poses); mouth~loudness: "
        "correlation.", "",
        *_table(result["behaviour"], ("listener/speaker", "beat", "keyframe speed peak", "keyframe step",
                                      "mouth~loudness")), "",
        "## Plots", "", *[f"![]({name})" for name in images], "",
    ]
    return atomic_write_text(out / "report.md", "\n".join(lines))
