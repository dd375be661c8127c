#!/usr/bin/env bash
# The bundled default model's whole recipe (docs/models.md): the people corpus, the five models,
# the paper's ablations and the half-precision releases into src/gesticulate/assets/default-model
# and models/default-ablations.
#
#   bash scripts/train_default_model.sh [WORKDIR]        (default WORKDIR: out/default-model)
#
# Two runs side by side with one torch thread each (faster than one run on two threads on a
# 2-core machine): the face chain and the body chain. Every step resumes from its last
# checkpoint and a finished model is skipped, so the same command continues an interrupted run.
set -euo pipefail
cd "$(dirname "$0")/.."
work=${1:-out/default-model}
corpus=$work/people bundle=$work/bundle
bash scripts/setup.sh all
g=.venv/bin/gesticulate
mkdir -p "$work"

# 32 scenes a person (their first 16 are those of a 16-scene corpus of the same seed, byte for byte); a corpus
# without its last scene (an earlier, smaller one) is written again
scenes=32
[ "$(ls "$corpus"/*/scene${scenes}_audio.wav 2>/dev/null | wc -l)" = 4 ] || $g synth --out "$corpus" --people 4 --scenes $scenes --minutes 3 --seed 7 --takes 3
$g data check "$corpus"

train() { $g train "$1" --data "$corpus" --out "$bundle" --steps "$2" --threads 1 "${@:3}"; }
face_chain() {  # about 2 hours
  train lip 700
  train face 1100
  train face 1100 --ablation "w/o L"
  train body 1300 --ablation "w/o A"
  train body 1300 --ablation uncond
}
body_chain() {  # about 2 hours (the body needs the VQ-VAE: half its guide poses pass through it)
  train vq 15000
  train body 2000
  train guide 2400
  train body 1300 --ablation "w/o P"
}
face_chain > "$work/face_chain.log" 2>&1 & face=$!
body_chain > "$work/body_chain.log" 2>&1 & body=$!
status=0
wait $face || { status=1; echo "the face chain failed: $work/face_chain.log" >&2; }
wait $body || { status=1; echo "the body chain failed: $work/body_chain.log" >&2; }
[ $status = 0 ] || exit 1

# the demo conversation's self speaks with bram's voice (piper/joe), so bram is whom generate moves by default
$g train release --out "$bundle" --to src/gesticulate/assets/default-model --person bram
# and its ablations beside it, for `gesticulate evaluate --ablations models/default-ablations`
$g train release --out "$bundle" --to models/default-ablations --ablations
