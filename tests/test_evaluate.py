from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner

from conftest import make_corpus
from gesticulate.cli import app
from gesticulate.data.layout import write_take
from gesticulate.evaluation.evaluate import MethodMotion, chunks_sha256, upsample_guide_poses
from gesticulate.generation.random_bundle import write_random_bundle
from gesticulate.rig import MANNEQUIN

pytestmark = pytest.mark.usefixtures("one_thread")


def test_upsampled_guide_poses_pass_through_the_keyframes() -> None:
    guide = np.random.default_rng(0).standard_normal((2, 3, 4))
    up = upsample_guide_poses(guide, 75)
    assert up.shape == (2, 75, 4)
    np.testing.assert_allclose(up[:, [0, 30, 60]], guide)
    np.testing.assert_allclose(up[:, 15], (guide[:, 0] + guide[:, 1]) / 2)
    np.testing.assert_allclose(up[:, 74], guide[:, 2])


def test_the_test_sets_digest_tells_one_changed_value() -> None:
    """Two reports rest on the same test set only if its digest is the same: one sample of audio or one value of
    one take moves it; copies of the same arrays do not."""
    rng = np.random.default_rng(0)
    audio = [rng.standard_normal((100, 2)).astype(np.float32) for _ in range(2)]
    body, face = rng.standard_normal((2, 2, 6, 4)).astype(np.float32), np.full((2, 2, 6, 3), np.nan, np.float32)
    takes = MethodMotion(body, face)  # lost face frames are NaN
    digest = chunks_sha256(audio, takes)
    assert digest == chunks_sha256([a.copy() for a in audio], MethodMotion(takes.body.copy(), takes.face.copy()))
    moved = takes.body.copy()
    moved[1, 0, 3, 2] += 1e-6
    assert chunks_sha256(audio, MethodMotion(moved, takes.face)) != digest
    assert chunks_sha256([audio[0], audio[1][::-1].copy()], takes) != digest


def test_evaluate_writes_the_report(tmp_path: Path) -> None:
    corpus = make_corpus(tmp_path / "c", MANNEQUIN.body_dim, MANNEQUIN.face_dim, frames=620)
    rng = np.random.default_rng(1)
    for path in corpus.glob("*_face_expression.npy"):
        np.save(path, rng.uniform(0, 1, np.load(path).shape).astype(np.float32))
    for name in ("scene05", "scene06", "scene07", "scene08"):  # a second ground-truth take of each test scene
        body, face = np.load(corpus / f"{name}_body_pose.npy"), np.load(corpus / f"{name}_face_expression.npy")
        write_take(corpus, name, 1, body + 0.01 * rng.standard_normal(body.shape), face[::-1])
    MANNEQUIN.save(corpus)
    model = write_random_bundle(tmp_path / "bundle", distilled=True)  # live streaming samples the distilled face
    ablations = write_random_bundle(tmp_path / "ablations", ablations=True, seed=1)
    shutil.rmtree(ablations / "body-uncond")  # an ablation not trained is left out, and the report says so
    out = tmp_path / "report"
    result = CliRunner().invoke(app, ["evaluate", "--model", str(model), "--data", str(corpus), "--out", str(out),
                                      "--samples", "2", "--steps", "2", "--chunks", "2",
                                      "--ablations", str(ablations), "--streaming", "--workers", "1"])
    assert result.exit_code == 0, result.output
    report = (out / "report.md").read_text()
    for heading in ("Table 1: body", "Table 1: face", "Table 2: lips", "| Ours |", "| KNN |", "| Random |",
                    "| VQ-only |", "| GT (other takes) |", "| Diffusion-only (w/o P) |", "| Ours w/o A |",
                    "| Ours w/o L |", "| Ours (streaming) |", "Not trained, so not in the tables: body-uncond"):
        assert heading in report
    data = json.loads((out / "results.json").read_text())
    body, face = data["table1"]["body"], data["table1"]["face"]
    assert data["chunks"] == 2 and body["Ours"]["FD_g"]["mean"] >= 0
    assert list(body) == ["GT (other takes)", "Random", "KNN", "VQ-only", "Diffusion-only (w/o P)", "Ours w/o A", "Ours",
                          "Ours (streaming)", "Ours (GT guide poses)"]
    assert list(face) == ["GT (other takes)", "Random", "KNN", "Ours w/o L", "Ours", "Ours (streaming)"]  # body
    assert list(data["table2"]) == ["Random", "KNN", "Ours w/o L", "Ours", "Ours (streaming)"]  # ablations: no face
    assert set(data["behaviour"]["Ours w/o L"]) == {"mouth~loudness"}
    assert set(data["behaviour"]["Ours w/o A"]) == {"listener/speaker", "beat", "keyframe speed peak",
                                                          "keyframe step"}
    assert set(data["figure7"]) == {"audio", "GT", "Ours", "Diffusion-only (w/o P)", "VQ-only"}
    assert len(data["test_set_sha256"]) == 64 and data["test_set_sha256"][:16] in report
    # the swapped-in models are the ablations': other weights, so other motion than the model's own
    assert body["Diffusion-only (w/o P)"]["FD_g"]["mean"] != body["Ours"]["FD_g"]["mean"]
    assert body["Ours (streaming)"]["FD_g"]["mean"] != body["Ours"]["FD_g"]["mean"]  # other windows, other motion
    assert all((out / f).is_file() for f in ("figure7.png", "fd_vs_diversity_body.png", "fd_vs_diversity_face.png"))


def test_evaluate_a_people_directory_person_by_person(tmp_path: Path) -> None:
    """Each person's test chunks, generated as that person; Random/KNN from that person's own training scenes."""
    from conftest import make_people
    from gesticulate.evaluation.evaluate import evaluate, test_set

    people = make_people(tmp_path / "people", ("ada", "bram"), MANNEQUIN.body_dim, MANNEQUIN.face_dim, frames=700)
    rng = np.random.default_rng(2)
    for person in ("ada", "bram"):
        for path in (people / person).glob("*_face_expression.npy"):
            np.save(path, rng.uniform(0, 1, np.load(path).shape).astype(np.float32))
        MANNEQUIN.save(people / person)
    corpora, chunks = test_set(people)
    assert set(corpora) == {"ada", "bram"}
    # round robin: everyone's first test scene, everyone's second, ...
    assert [(c.person, c.scene) for c in chunks[:4]] == [("ada", "scene04"), ("bram", "scene04"), ("ada", "scene05"),
                                                         ("bram", "scene05")]
    model = write_random_bundle(tmp_path / "bundle", people=("ada", "bram"))
    result = evaluate(model, people, samples=2, steps=2, chunks=4)
    assert result["people"] == {"ada": 2, "bram": 2} and result["test_scenes"] == 4 and result["seconds"] == 80
    assert result["table1"]["body"]["Ours"]["FD_g"]["mean"] >= 0
    assert "Ours (streaming)" not in result["table1"]["body"]  # only when asked for


def test_evaluate_in_worker_processes_draws_the_same_figures(tmp_path: Path) -> None:
    """The chunks spread over two worker processes (each loading the pipelines) give the figures of one process."""
    from conftest import make_people
    from gesticulate.evaluation.evaluate import evaluate

    people = make_people(tmp_path / "people", ("ada", "bram"), MANNEQUIN.body_dim, MANNEQUIN.face_dim, frames=700)
    for person in ("ada", "bram"):
        MANNEQUIN.save(people / person)
    model = write_random_bundle(tmp_path / "bundle", people=("ada", "bram"))
    ablations = write_random_bundle(tmp_path / "ablations", people=("ada", "bram"), ablations=True, seed=1)
    done: list[int] = []
    options = dict(samples=2, steps=2, chunks=2, repeats=2, ablations_dir=ablations)
    two = evaluate(model, people, workers=2, progress=lambda d, n: done.append((d, n)), **options)
    assert sorted(done) == [(d, 4) for d in range(1, 5)]  # every (repeat, chunk) reported once
    one = evaluate(model, people, workers=1, **options)
    assert json.dumps(two, sort_keys=True) == json.dumps(one, sort_keys=True)  # NaN too (no speech, no ratio)
    assert "Ours w/o A" in two["table1"]["body"] and "Ours w/o L" in two["table1"]["face"]
