"""Evaluation: the paper's metrics, baselines and the report."""
