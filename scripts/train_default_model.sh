#!/usr/bin/env bash
# The bundled default model's whole recipe (docs/models.md): the people corpus, the five models,
# the paper's ablations and the half-precision releases into src/gesticulate/assets/default-model
# and models/default-ablations.
#
#   bash scripts/train_default_model.sh [WORKDIR] [all|model|ablations|distil]   (default: out/default-model all)
#
# Three stages, each under 2.5 hours on 2 cores: "model" (the corpus, the five models, the bundle's release),
# "ablations" (the paper's four ablations and their release) and "distil" (the face distilled into live streaming's
# few-step face, after "model", and its release); "all" runs all three. The first two run two chains side by side
# with one torch thread each (faster than one run on two threads on a 2-core machine). Every
# step resumes from its last checkpoint and a finished model is skipped, so the same command continues an
# interrupted run.
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-out/default-model} stage=${2:-all}
case $stage in all|model|ablations|distil) ;; *) echo "unknown stage '$stage': choose all, model, ablations or distil" >&2
  exit 2;; esac
corpus=$work/people bundle=$work/bundle
continued=$work/continued  # the faces trained on gently; released over the bundle's 3000-step ones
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

# 600 more steps from the bundle's 3000-step face $1 (face or face-wo-L), from a lower peak lr: the eyes'
# events (blinks, gaze) come nearer the data's (docs/models.md, "Where the face's FD_g comes from: its eyes")
continue_face() {
  mkdir -p "$continued/lip"  # the face with the lip regressor trains on the bundle's, frozen
  find "$bundle/lip" -maxdepth 1 -type f -exec cp {} "$continued/lip/" \;
  $g train face --data "$corpus" --out "$continued" --steps 600 --lr 1e-4 --warmup-steps 50 --threads 1 \
    --start-from "$bundle/$1" "${@:2}"
}

face_models() {  # about 2 h 15 min
  train lip 700
  train face 3000
  continue_face face
}
body_models() {  # about 1 h 30 min (the body needs the VQ-VAE: half its guide poses pass through it)
  train vq 15000
  train body 2000
  train guide 2400
}
face_ablation() {  # about 1 h 35 min
  train face 3000 --ablation "w/o L"
  continue_face face-wo-L --ablation "w/o L"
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
fi
if [ "$stage" = all ] || [ "$stage" = ablations ]; then
  side_by_side face_ablation body_ablations
  # beside the bundle, for `gesticulate evaluate --ablations models/default-ablations`
  $g train release --out "$bundle" --to models/default-ablations --ablations
  $g train release --out "$continued" --to models/default-ablations --ablations  # the continued face w/o L
fi
if [ "$stage" = all ] || [ "$stage" = distil ]; then
  # the continued face distilled into 4 single passes, from windows' prefixes as well as whole ones (docs/models.md,
  # "A face distilled for live streaming", "A distilled face for a stream's short windows"), alone on both cores;
  # released into the bundle beside the face it came from
  $g train face --data "$corpus" --out "$continued" --steps 1000 --lr 1e-4 --warmup-steps 50 --threads 2 \
    --distil-from "$continued/face"
  $g train release --out "$continued" --to src/gesticulate/assets/default-model --person bram
fi
