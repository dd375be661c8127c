"""Training on Lightning: one module per model of the paper, checkpoint/resume, logs, EMA."""
