"""The files of a model directory (`models.checkpoint` writes and reads them), named without importing torch."""

CONFIG_FILE = "config.json"
WEIGHTS_FILE = "model.safetensors"
