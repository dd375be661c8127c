#!/usr/bin/env bash
# The bundled default model's whole recipe (docs/models.md): the people corpus, the five models,
# the paper's ablations and the half-precision releases into src/gesticulate/assets/default-model
# and models/default-ablations.
#
#   bash scripts/train_default_model.sh [WORKDIR] [all|model|ablations|distil]   (default: out/default-model all)
#
# Three stages, each under 2.5 hours on 2 cores: "model" (the corpus, the five models, the bundle's release),
# "ablations" (the paper's four ablations and their release) and "distil" (the face trained on again, the lip
# regressor trained on and the face on it, that face distilled into live streaming's few-step face, the body distilled
# into the low-latency stream's, after "model", and their release); "all" runs all three. The first two run
# two chains side by side with one torch thread each (faster than one run on two threads on a 2-core machine). Every
# step resumes from its last checkpoint and a finished model is skipped, so the same command continues an
# interrupted run.
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-out/default-model} stage=${2:-all}
case $stage in all|model|ablations|distil) ;; *) echo "unknown stage '$stage': choose all, model, ablations or distil" >&2
  exit 2;; esac
corpus=$work/people bundle=$work/bundle
continued=$work/continued  # the faces trained on gently; released over the bundle's 3000-step ones
again=$work/continued-again  # and 600 steps more the same way, released over those
lipped=$work/continued-lip  # the lip regressor trained on, and that face 600 steps on it, released over those
continued_body=$work/continued-body  # the body trained on gently, released over the bundle's
bash scripts/setup.sh all
g=.venv/bin/gesticulate
mkdir -p "$work"

train() { $g train "$1" --data "$corpus" --out "$bundle" --steps "$2" --threads 1 "${@:3}"; }
side_by_side() {  # two chains (shell functions), each logged to WORKDIR/NAME.log
  "$1" > "$work/$1.log" 2>&1 & local a=$!
  "$2" > "$work/$2.log" 2>&1 & local b=$!
  local status=0
  wait $a || { status=1; echo "$1 failed: $work/$1.log" >&2; }
  wait $b || { status=1; echo "$2 failed: $work/$2.log" >&2; }
  return $status
}

# $4 more steps of the model $3 (face, face-wo-L or body) in directory $1, into directory $2, from a lower peak lr,
# beside a copy of the bundle's model it trains on (the face's lip regressor, frozen; the body's VQ-VAE): the faces'
# eyes (blinks, gaze) come nearer the data's (docs/models.md, "Where the face's FD_g comes from: its eyes"), and twice
# the faces and once the body nearer still ("Trained on again: the faces and the body")
continue_model() {
  local kind=${3%%-*} on=lip
  [ "$kind" = face ] || on=vq
  mkdir -p "$2/$on"
  find "$bundle/$on" -maxdepth 1 -type f -exec cp {} "$2/$on/" \;
  $g train "$kind" --data "$corpus" --out "$2" --steps "$4" --lr 1e-4 --warmup-steps 50 --threads 1 \
    --start-from "$1/$3" "${@:5}"
}

face_models() {  # about 2 h 15 min
  train lip 700
  train face 3000
  continue_model "$bundle" "$continued" face 600
}
body_models() {  # about 1 h 55 min (the body needs the VQ-VAE: half its guide poses pass through it)
  train vq 15000
  train body 2000
  train guide 2400
  continue_model "$bundle" "$continued_body" body 1000
}
face_ablation() {  # about 1 h 55 min
  train face 3000 --ablation "w/o L"
  continue_model "$bundle" "$continued" face-wo-L 600 --ablation "w/o L"
  continue_model "$continued" "$again" face-wo-L 600 --ablation "w/o L"
}
body_ablations() {  # about 1 h 15 min
  train body 1300 --ablation "w/o P"
  train body 1300 --ablation "w/o A"
  train body 1300 --ablation uncond
}

if [ "$stage" = all ] || [ "$stage" = model ]; then
  # 32 scenes a person (their first 16 are those of a 16-scene corpus of the same seed, byte for byte); a corpus
  # without its last scene (an earlier, smaller one) is written again
  scenes=32
  [ "$(ls "$corpus"/*/scene${scenes}_audio.wav 2>/dev/null | wc -l)" = 4 ] || $g synth --out "$corpus" --people 4 --scenes $scenes --minutes 3 --seed 7 --takes 3
  $g data check "$corpus"
  side_by_side face_models body_models
  # the demo conversation's self speaks with bram's voice (piper/joe), so bram is whom generate moves by default
  $g train release --out "$bundle" --to src/gesticulate/assets/default-model --person bram
  $g train release --out "$continued" --to src/gesticulate/assets/default-model --person bram  # the continued face
  $g train release --out "$continued_body" --to src/gesticulate/assets/default-model --person bram  # and body
fi
if [ "$stage" = all ] || [ "$stage" = ablations ]; then
  side_by_side face_ablation body_ablations
  # beside the bundle, for `gesticulate evaluate --ablations models/default-ablations`
  $g train release --out "$bundle" --to models/default-ablations --ablations
  $g train release --out "$again" --to models/default-ablations --ablations  # the face w/o L trained on twice
fi
if [ "$stage" = all ] || [ "$stage" = distil ]; then
  # the continued face trained on again (as its w/o L ablation was); the lip regressor trained 2000 steps more (its
  # 700 were far from converged) and that face 600 steps more on it (docs/models.md, "A lip regressor trained on");
  # that face distilled into 4 single passes, from windows' prefixes as well as whole ones ("A face distilled for
  # live streaming", "A distilled face for a stream's short windows"); alone on both cores; all three released into
  # the bundle
  continue_model "$continued" "$again" face 600 --threads 2  # the later --threads wins over the function's 1
  $g train lip --data "$corpus" --out "$lipped" --steps 2000 --threads 2 --start-from "$bundle/lip"
  $g train face --data "$corpus" --out "$lipped" --steps 600 --lr 1e-4 --warmup-steps 50 --threads 2 \
    --start-from "$again/face"  # on OUT's lip regressor, the one just trained
  $g train face --data "$corpus" --out "$lipped" --steps 1000 --lr 1e-4 --warmup-steps 50 --threads 2 \
    --distil-from "$lipped/face"
  $g train release --out "$lipped" --to src/gesticulate/assets/default-model --person bram
  # the continued body distilled into 2 single passes, from prefixes that end at any frame, for the low-latency
  # stream (docs/models.md, "A distilled body"), and released into the bundle
  $g train body --data "$corpus" --out "$continued_body" --steps 1000 --lr 1e-4 --warmup-steps 50 --threads 2 \
    --distil-from "$continued_body/body"
  $g train release --out "$continued_body" --to src/gesticulate/assets/default-model --person bram
fi
