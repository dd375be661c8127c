"""The synthetic corpus generator: layout, determinism, held-out voices, people whose traits
persist across scenes and takes, and that the motion follows the audio (mouth with the voice,
body stiller while listening)."""

from __future__ import annotations

import hashlib
import json
import shutil
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pytest
import soundfile as sf

from gesticulate.data.layout import (
    SAMPLE_RATE,
    SAMPLES_PER_FRAME,
    scene_names,
    scene_paths,
    split_scenes,
    take_paths,
)
from gesticulate.rig.blendshapes import FACE_DIM, blendshape_index
from gesticulate.rig.metadata import RigMetadata
from gesticulate.rig.pose import POSE_DIM, joint_positions
from gesticulate.rig.skeleton import joint_index
from gesticulate.synth import (
    HELD_OUT_VOICES,
    TRAIN_VOICES,
    VOICES,
    partner_motion,
    sanity_figures,
    synthesize_corpus,
    synthesize_people,
)
from gesticulate.synth.corpus import INFO_FILE, corpus_specs, run_scene
from gesticulate.synth.phones import Phone
from gesticulate.synth.scene import SceneSpec

pytestmark = pytest.mark.skipif(
    shutil.which("flite") is None or shutil.which("espeak-ng") is None,
    reason="the synthetic corpus needs flite and espeak-ng (apt install flite espeak-ng)",
)

SCENES, MINUTES, SEED, TAKES = 8, 0.25, 3, 2
MOUTH_LOUDNESS_MIN = 0.5
LISTEN_SPEAK_MAX = 0.5
MAX_JOINT_SPEED = 6.0  # m/s: anything faster is a jump, not a gesture


@pytest.fixture(scope="module")
def corpus(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("synth")
    calls: list[tuple[int, int]] = []
    names = synthesize_corpus(out, SCENES, MINUTES, SEED, takes=TAKES, progress=lambda d, n: calls.append((d, n)))
    assert names == scene_names(out)
    assert calls[-1] == (SCENES, SCENES)
    return out


def _digest(directory: Path) -> dict[str, str]:
    return {str(p.relative_to(directory)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(directory.rglob("*")) if p.is_file()}


def test_layout(corpus: Path) -> None:
    frames = int(round(MINUTES * 60 * 30))
    assert RigMetadata.load(corpus).is_mannequin
    for name in scene_names(corpus):
        paths = scene_paths(corpus, name)
        info = sf.info(paths["audio"])
        assert info.samplerate == SAMPLE_RATE and info.channels == 2
        audio, _ = sf.read(paths["audio"], dtype="float32")
        body, face = np.load(paths["body"]), np.load(paths["face"])
        assert body.shape == (frames, POSE_DIM) and face.shape == (frames, FACE_DIM)
        assert audio.shape == (frames * SAMPLES_PER_FRAME, 2)
        assert np.isfinite(body).all() and np.isfinite(face).all()
        rms = np.sqrt(np.mean(audio**2, axis=0))
        assert (rms > 10 ** (-45 / 20)).all() and (np.abs(audio).max() < 1.0), "both people talk at sane levels"
        p_body, p_face = partner_motion(corpus, name)
        assert p_body.shape == body.shape and p_face.shape == face.shape and not np.allclose(p_body, body)


def test_partner_motion_falls_back_to_a_still_pose(tmp_path: Path) -> None:
    body, face = partner_motion(tmp_path, "scene01", 12)
    assert body.shape == (12, POSE_DIM) and face.shape == (12, FACE_DIM)
    assert np.allclose(body, body[0]) and not face.any()


def test_missing_frames_and_face_range(corpus: Path) -> None:
    for name in scene_names(corpus):
        paths = scene_paths(corpus, name)
        face, missing = np.load(paths["face"]), np.load(paths["missing"])
        assert missing.dtype.kind == "i" and np.all(np.diff(missing) > 0)
        assert ((missing >= 0) & (missing < len(face))).all()
        tracked = np.ones(len(face), bool)
        tracked[missing] = False
        assert face[tracked].min() >= 0.0 and face[tracked].max() <= 1.0


def test_dropouts_are_short_runs_of_junk() -> None:
    from gesticulate.synth.dropouts import LENGTH, dropouts

    face = np.full((30 * 60 * 20, FACE_DIM), 0.5, np.float32)  # 20 minutes
    junk, missing = dropouts(np.random.default_rng(1), face)
    assert len(missing) >= LENGTH[0] and len(missing) < 0.05 * len(face)
    runs = np.split(missing, np.flatnonzero(np.diff(missing) > 1) + 1)
    assert all(len(r) <= 2 * LENGTH[1] for r in runs)
    keep = np.ones(len(face), bool)
    keep[missing] = False
    assert np.array_equal(junk[keep], face[keep]) and not np.isclose(junk[missing], 0.5).all(axis=1).any()


def test_takes_for_test_scenes_only(corpus: Path) -> None:
    names = scene_names(corpus)
    test = set(split_scenes(names)["test"])
    for name in names:
        extra = take_paths(corpus, name, 1)
        assert extra["body"].exists() == (name in test)
        assert not take_paths(corpus, name, TAKES)["body"].exists()
        if name in test:
            body0 = np.load(scene_paths(corpus, name)["body"])
            body1, face1 = np.load(extra["body"]), np.load(extra["face"])
            assert body1.shape == body0.shape and face1.shape[0] == body0.shape[0]
            assert not np.allclose(body0, body1), "another take draws other gestures"
            assert face1.min() >= 0.0 and face1.max() <= 1.0


def test_voices_held_out(corpus: Path) -> None:
    engines = {v.engine for v in VOICES}
    assert len(engines) >= 2 and set(HELD_OUT_VOICES) <= {v.name for v in VOICES}
    assert not set(HELD_OUT_VOICES) & set(TRAIN_VOICES)
    info = json.loads((corpus / INFO_FILE).read_text())["scenes"]
    test = set(split_scenes(scene_names(corpus))["test"])
    for name, scene in info.items():
        voices = {scene["self"]["voice"], scene["partner"]["voice"]}
        if name in test:
            assert scene["self"]["voice"] in HELD_OUT_VOICES
        else:
            assert not voices & set(HELD_OUT_VOICES)


def test_motion_follows_audio(corpus: Path) -> None:
    figures = sanity_figures(corpus)
    assert figures.scenes == SCENES
    assert figures.mouth_loudness_correlation > MOUTH_LOUDNESS_MIN
    assert figures.listener_speaker_motion_ratio < LISTEN_SPEAK_MAX


def test_face_behaviour(corpus: Path) -> None:
    from gesticulate.analysis import mouth_opening, speaking
    from gesticulate.rig.blendshapes import blendshape_index as bi

    blinks, minutes, away_talking, away_listening, open_silent = 0, 0.0, [], [], []
    for name in scene_names(corpus):
        paths = scene_paths(corpus, name)
        face, missing = np.load(paths["face"]), np.load(paths["missing"])
        audio, _ = sf.read(paths["audio"], dtype="float32")
        keep = np.ones(len(face), bool)
        keep[missing] = False
        me, other = speaking(audio[:, 0])[keep], speaking(audio[:, 1])[keep]
        f = face[keep]
        lid = f[:, bi("eyeBlinkLeft")]
        blinks += int(((lid[1:] > 0.5) & (lid[:-1] <= 0.5)).sum())
        minutes += len(f) / (30 * 60)
        away = f[:, [bi("eyeLookOutLeft"), bi("eyeLookInLeft"), bi("eyeLookUpLeft"), bi("eyeLookDownLeft")]].max(1) > 0.15
        away_talking.append(away[me & ~other])
        away_listening.append(away[other & ~me])
        open_silent.append(mouth_opening(f)[~me])
    assert 10 <= blinks / minutes <= 30
    assert np.concatenate(away_talking).mean() > 2 * np.concatenate(away_listening).mean()
    assert np.concatenate(open_silent).mean() < 0.05


def test_body_is_smooth_and_hands_stay_out_of_the_torso(corpus: Path) -> None:
    _smooth_and_outside_the_torso([np.load(scene_paths(corpus, n)["body"]) for n in scene_names(corpus)[:2]])


def _smooth_and_outside_the_torso(scenes: list[np.ndarray]) -> None:
    pos = np.concatenate([joint_positions(body) for body in scenes])
    speed = np.concatenate([np.linalg.norm(np.diff(joint_positions(body), axis=0), axis=-1) * 30 for body in scenes])
    assert speed.max() < MAX_JOINT_SPEED
    for side in "LR":
        w = pos[:, joint_index(f"{side}_Wrist")]
        inside = (np.abs(w[:, 0]) < 0.12) & (w[:, 1] > -0.4) & (w[:, 1] < 0.05) & (w[:, 2] < 0.12)
        assert not inside.any(), "the wrist went into the torso"


def test_deterministic(tmp_path: Path) -> None:
    """Same seed, same bytes (piper's noise is seeded, espeak-ng runs in a fresh process)."""
    specs = [SceneSpec("scene01", 0, 11, 150, "train", "piper/joe", "espeak/en-us+f2"),
             SceneSpec("scene02", 1, 11, 150, "train", "flite/slt", "espeak/en-gb-scotland+m7")]
    other = SceneSpec("scene01", 0, 12, 150, "train", "piper/joe", "espeak/en-us+f2")
    jobs = [(spec, run) for run in ("a", "b") for spec in specs] + [(other, "c")]
    with ThreadPoolExecutor(2) as pool:  # each runs in its own process
        list(pool.map(lambda job: run_scene(job[0], tmp_path / job[1]), jobs))
    digests = [_digest(tmp_path / run) for run in ("a", "b")]
    assert digests[0] == digests[1] and len(digests[0]) == 12  # 2 scenes x (4 files + the partner's 2)
    a, _ = sf.read(tmp_path / "a" / "scene01_audio.wav")
    c, _ = sf.read(tmp_path / "c" / "scene01_audio.wav")
    assert not np.array_equal(a, c)


def test_demo_conversation(tmp_path: Path) -> None:
    from gesticulate.synth import synthesize_conversation

    name = synthesize_conversation(tmp_path, seconds=3.0, seed=1)
    assert scene_names(tmp_path) == [name]
    body, face = partner_motion(tmp_path, name)
    assert body.shape == (90, POSE_DIM) and face.shape == (90, FACE_DIM)


def test_refuses_to_mix_with_another_corpus(corpus: Path, tmp_path: Path) -> None:
    shutil.copytree(corpus, tmp_path / "old")
    with pytest.raises(FileExistsError):
        synthesize_corpus(tmp_path / "old", 2, 0.05, 0)


def test_too_large_a_corpus_is_refused_before_any_work(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="GB is free under"):
        synthesize_corpus(tmp_path / "huge", 100_000_000, 0.05, 0)  # 85 TB
    with pytest.raises(ValueError, match="GB of memory is free"):
        synthesize_people(tmp_path / "long", 1, 1, 1e6, 0)  # one scene of 1e6 minutes
    assert not (tmp_path / "huge").exists() and not (tmp_path / "long").exists()


def test_specs_split_and_small_corpora() -> None:
    specs = corpus_specs(8, 0.1, 0, takes=3)
    assert [s.takes for s in specs] == [1, 1, 1, 1, 3, 3, 3, 3]
    assert [s.split for s in specs][:4] == ["train", "train", "val", "val"]
    small = corpus_specs(2, 0.1, 0, takes=3)
    assert all(s.split == "train" and s.takes == 1 for s in small)
    assert not {s.self_voice for s in small} & set(HELD_OUT_VOICES)
    with pytest.raises(ValueError):
        corpus_specs(0, 1.0, 0)


def test_lip_sync_shapes() -> None:
    from gesticulate.synth.visemes import SHAPE, mouth_shapes

    phones = [Phone("aa", 0.5, 0.7), Phone("m", 0.7, 0.8), Phone("aa", 0.8, 1.0), Phone("uw", 1.0, 1.3),
              Phone("f", 1.3, 1.4)]
    t = np.array([0.2, 0.6, 0.75, 0.9, 1.2, 1.35, 1.9])
    s = {name: mouth_shapes(phones, t - 0.02, 2.0)[:, k] for k, name in enumerate(SHAPE)}
    opening = s["jaw"] * (1 - s["seal"])
    assert opening[0] < 0.01 and opening[-1] < 0.01, "closed in silence"
    assert opening[1] > 0.4 and opening[3] > 0.4, "open on /a/"
    assert opening[2] < 0.1 and s["press"][2] > 0.3, "lips pressed on /m/"
    assert s["pucker"][4] > 0.5, "rounded on /u/"
    assert s["roll_lower"][5] > 0.3, "lower lip tucked on /f/"


@pytest.mark.parametrize("voice_name", ["piper/joe", "flite/slt", "espeak/en-us+m3"])
def test_engines_report_phone_timing(voice_name: str) -> None:
    from gesticulate.synth.voices import Voicebox, draw_speaker

    rng = np.random.default_rng(0)
    utt = Voicebox(seed=0).speak(draw_speaker(voice_name, rng), "Mm-hmm. Oh really? Tell me more!", rng)
    assert utt.audio.dtype == np.float32 and utt.duration > 0.8
    spoken = [p for p in utt.phones if p.label != "pau"]
    assert spoken[0].label == "m" and any(p.is_vowel for p in spoken)
    assert all(b.start >= a.start for a, b in zip(utt.phones, utt.phones[1:]))
    assert abs(utt.phones[-1].end - utt.duration) < 0.05
    voiced = np.concatenate([utt.audio[int(p.start * SAMPLE_RATE):int(p.end * SAMPLE_RATE)] for p in spoken])
    assert np.sqrt(np.mean(voiced**2)) > 3 * np.sqrt(np.mean(utt.audio[: int(0.01 * SAMPLE_RATE)] ** 2) + 1e-12)


def test_bundled_lines() -> None:
    from gesticulate.synth.lines import ACTS, bank

    sizes = {act: len(bank(act)) for act in ACTS}
    assert sum(sizes.values()) >= 300 and min(sizes.values()) >= 15
    assert "Mm-hmm." in bank("backchannel")


def test_gesture_vocabulary_keeps_hands_out_of_the_body() -> None:
    from gesticulate.synth.controls import ARM, HAND, INDEX, neutral, to_pose
    from gesticulate.synth.gestures import REST_POSTURES, VOCABULARY
    from gesticulate.synth.handshapes import handshape

    assert len(VOCABULARY) >= 8 and len({g.shapes for g in VOCABULARY}) >= 6
    poses = [(p, "relaxed") for pair in REST_POSTURES.values() for p in pair[:2]]
    poses += [(getattr(g, k), g.shapes[-1]) for g in VOCABULARY for k in ("prep", "stroke")]
    controls = []
    for pose, shape in poses:
        c = neutral()
        for side in "LR":
            for name, value in zip(ARM, pose.vector()):
                c[INDEX[f"{side}_{name}"]] = value
            for name in HAND:
                c[INDEX[f"{side}_{name}"]] = handshape(shape)[name]
        controls.append(c)
    pos = joint_positions(to_pose(np.array(controls)))
    hands = [joint_index(n) for n in ("L_Wrist", "L_Elbow", "L_Index3", "L_Middle3", "L_Thumb3")]
    p = pos[:, hands]
    inside = (np.abs(p[..., 0]) < 0.12) & (p[..., 1] > -0.45) & (p[..., 1] < 0.05) & (p[..., 2] < 0.13)
    assert not inside.any()


# --- people ---------------------------------------------------------------------------------------

PEOPLE_SCENES, PEOPLE_MINUTES, PEOPLE_SEED = 7, 0.25, 5


@pytest.fixture(scope="module")
def people(tmp_path_factory: pytest.TempPathFactory) -> Path:
    from gesticulate.synth import synthesize_people

    out = tmp_path_factory.mktemp("people")
    corpora = synthesize_people(out, 2, PEOPLE_SCENES, PEOPLE_MINUTES, PEOPLE_SEED, takes=2)
    assert list(corpora) == ["ada", "bram"] and all(len(v) == PEOPLE_SCENES for v in corpora.values())
    return out


def _tracked_face(directory: Path, name: str, take: int = 0) -> np.ndarray:
    paths = scene_paths(directory, name)
    face = np.load(paths["face"] if take == 0 else take_paths(directory, name, take)["face"])
    keep = np.ones(len(face), bool)
    keep[np.load(paths["missing"])] = False
    return face[keep]


def test_people_layout_passes_data_check(people: Path, tmp_path: Path) -> None:
    from typer.testing import CliRunner

    from gesticulate.cli import app
    from gesticulate.data.check import check_corpus

    for person in ("ada", "bram"):
        assert check_corpus(people / person) == []
        assert RigMetadata.load(people / person).is_mannequin
        names = scene_names(people / person)
        assert len(names) == PEOPLE_SCENES
        for name in split_scenes(names)["test"]:
            assert take_paths(people / person, name, 1)["body"].exists()
    result = CliRunner().invoke(app, ["data", "check", str(people)])
    assert result.exit_code == 0 and "no problem (2 people)" in result.output, result.output
    broken = tmp_path / "people"
    shutil.copytree(people, broken)
    np.save(broken / "bram" / "scene01_body_pose.npy", np.zeros((3, 3), np.float32))  # break one person
    result = CliRunner().invoke(app, ["data", "check", str(broken)])
    assert result.exit_code == 1 and "bram" in result.output and "ada" not in result.output


def test_people_directory_lists_persons(people: Path, corpus: Path, tmp_path: Path) -> None:
    from gesticulate.data.layout import CorpusError
    from gesticulate.data.people import open_people, person_corpora

    assert person_corpora(people) == {"ada": people / "ada", "bram": people / "bram"}
    assert person_corpora(corpus) == {}  # a corpus itself (its takes/ and partner/ are not people)
    with pytest.raises(CorpusError, match="corpus itself"):
        open_people(corpus)
    with pytest.raises(CorpusError, match="not a directory"):
        person_corpora(tmp_path / "nowhere")
    opened = open_people(people, validate=False)
    assert list(opened) == ["ada", "bram"] and opened["ada"].directory == people / "ada"


def test_pooled_stats_are_made_again_for_other_train_scenes(people: Path, tmp_path: Path) -> None:
    from gesticulate.data.people import open_people, people_stats

    copy = tmp_path / "people"
    shutil.copytree(people, copy)
    first = people_stats(copy, open_people(copy, validate=False))
    assert (copy / "data_stats.npz").is_file()
    for path in (copy / "ada").glob("scene01_*"):  # one scene more: scene02 moves from val to train
        shutil.copy(path, path.with_name(path.name.replace("scene01", f"scene{PEOPLE_SCENES + 1:02d}")))
    more = people_stats(copy, open_people(copy, validate=False))
    assert not np.allclose(more.pose_mean, first.pose_mean)
    assert np.array_equal(people_stats(copy, open_people(copy, validate=False)).pose_mean, more.pose_mean)


def test_person_traits_persist_across_scenes(people: Path) -> None:
    from dataclasses import asdict

    from gesticulate.synth.people import person

    for name in ("ada", "bram"):
        me = person(name)
        info = json.loads((people / name / INFO_FILE).read_text())
        assert info["person"] == json.loads(json.dumps(asdict(me)))
        scenes = info["scenes"]
        assert {s["self"]["voice"] for s in scenes.values()} == {me.voice}
        assert {(s["self"]["rate"], s["self"]["pitch"], s["self"]["level_db"]) for s in scenes.values()} == {
            (me.rate, me.pitch, me.level_db)}
        assert len({s["partner"]["voice"] for s in scenes.values()}) > 1, "partners vary from scene to scene"
        assert all(s["person"] == name and s["session"]["posture"] in me.postures for s in scenes.values())
        for scene, s in scenes.items():  # the resting lids are the person's, drooping a little more on some days
            lid = np.median(_tracked_face(people / name, scene)[:, blendshape_index("eyeBlinkLeft")])
            assert lid == pytest.approx(s["session"]["lid"], abs=1e-6)
            assert me.lid * 0.8 - 1e-6 <= lid <= me.lid * 1.25 + 1e-6


def test_people_move_smoothly_and_outside_the_torso(people: Path) -> None:
    for name in ("ada", "bram"):
        directory = people / name
        test = split_scenes(scene_names(directory))["test"]
        _smooth_and_outside_the_torso([np.load(scene_paths(directory, n)["body"]) for n in scene_names(directory)]
                                      + [np.load(take_paths(directory, n, 1)["body"]) for n in test])


def test_dominant_hand_moves_more(people: Path) -> None:
    from gesticulate.synth.people import person

    for name in ("ada", "bram"):
        travel = {}
        for side in "LR":
            wrist = joint_index(f"{side}_Wrist")
            travel[side] = sum(
                np.linalg.norm(np.diff(joint_positions(np.load(scene_paths(people / name, n)["body"]))[:, wrist], axis=0),
                               axis=-1).sum()
                for n in scene_names(people / name))
        other = "L" if person(name).dominant == "R" else "R"
        assert travel[person(name).dominant] > 1.1 * travel[other], (name, travel)


def test_takes_share_the_person_and_audio_but_differ_in_motion(people: Path) -> None:
    info = json.loads((people / "ada" / INFO_FILE).read_text())["scenes"]
    test = split_scenes(scene_names(people / "ada"))["test"]
    for name in test:
        body0, body1 = np.load(scene_paths(people / "ada", name)["body"]), np.load(take_paths(people / "ada", name, 1)["body"])
        assert body0.shape == body1.shape and not np.allclose(body0, body1), "another take draws other gestures"
        face0, face1 = _tracked_face(people / "ada", name), np.load(take_paths(people / "ada", name, 1)["face"])
        mood = info[name]["session"]["mood"]
        for face in (face0, face1):  # the same day: the same resting lids and baseline smile in every take
            assert np.median(face[:, blendshape_index("eyeBlinkLeft")]) == pytest.approx(info[name]["session"]["lid"])
            assert face[:, blendshape_index("mouthSmileLeft")].min() == pytest.approx(mood, abs=1e-6)
    # a take is the scene's audio animated again: the self's mouth follows the same voice in every take
    audio, _ = sf.read(scene_paths(people / "ada", test[0])["audio"], dtype="float32")
    from gesticulate.synth import sanity_figures

    assert sanity_figures(people / "ada").mouth_loudness_correlation > MOUTH_LOUDNESS_MIN
    jaw = [np.load(p)[:, blendshape_index("jawOpen")] for p in
           (scene_paths(people / "ada", test[0])["face"], take_paths(people / "ada", test[0], 1)["face"])]
    tracked = np.ones(len(jaw[0]), bool)
    tracked[np.load(scene_paths(people / "ada", test[0])["missing"])] = False
    assert len(audio) == len(jaw[0]) * SAMPLES_PER_FRAME
    assert np.corrcoef(jaw[0][tracked], jaw[1][tracked])[0, 1] > 0.9, "the lips speak the same words"


def test_people_refuses_bad_input(people: Path, corpus: Path, tmp_path: Path) -> None:
    from gesticulate.synth import PEOPLE, synthesize_people

    with pytest.raises(ValueError, match="people must be 1 to"):
        synthesize_people(tmp_path / "x", len(PEOPLE) + 1, 7, 0.05, 0)
    with pytest.raises(FileExistsError, match="other people"):
        synthesize_people(people, 1, PEOPLE_SCENES, PEOPLE_MINUTES, PEOPLE_SEED)  # bram's corpus would mix in
    with pytest.raises(FileExistsError, match="corpus itself"):
        synthesize_people(corpus, 1, 7, 0.05, 0)


def test_person_validation_and_strangers() -> None:
    from dataclasses import replace

    from gesticulate.synth.people import PEOPLE, person, stranger

    assert len(PEOPLE) >= 4 and len({p.voice for p in PEOPLE}) == len(PEOPLE)
    assert {p.dominant for p in PEOPLE} == {"L", "R"}
    assert not {p.voice for p in PEOPLE} & set(HELD_OUT_VOICES)
    with pytest.raises(ValueError, match="unknown gesture type"):
        replace(PEOPLE[0], repertoire={"juggle": 1.0})
    with pytest.raises(ValueError, match="unknown hand shape"):
        replace(PEOPLE[0], hand_shapes={"beat": ("claw",)})
    with pytest.raises(KeyError, match="unknown voice"):
        replace(PEOPLE[0], voice="espeak/nobody")
    with pytest.raises(KeyError, match="unknown person"):
        person("zed")
    a, b = stranger(np.random.default_rng(0), "flite/slt"), stranger(np.random.default_rng(1), "flite/slt")
    assert a != b and a == stranger(np.random.default_rng(0), "flite/slt")
