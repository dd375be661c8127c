"""The paper's Table 2 on lip keypoints: mouth-opening distance errors and lip-region L2.

Vertical distance = top to bottom lip midpoint along y; horizontal = left to right mouth corner
along x (a smile widens it). Errors are squared differences between generated and ground-truth
distances, in mm^2 as in the paper; Mesh L2 is the mean squared distance of every lip keypoint.
"""

from __future__ import annotations

import numpy as np

MM = 1000.0  # keypoints are in metres


def lip_errors(gt: np.ndarray, pred: np.ndarray, *, upper: int, lower: int, left: int, right: int) -> dict[str, float]:
    """gt, pred: (..., K, 3) lip keypoints of the same frames; the four indices pick the keypoints."""
    gt, pred = np.asarray(gt, np.float64) * MM, np.asarray(pred, np.float64) * MM
    if gt.shape != pred.shape:
        raise ValueError(f"ground-truth keypoints {gt.shape} and predicted {pred.shape} differ in shape")

    def vertical(k: np.ndarray) -> np.ndarray:
        return np.abs(k[..., upper, 1] - k[..., lower, 1])

    def horizontal(k: np.ndarray) -> np.ndarray:
        return np.abs(k[..., left, 0] - k[..., right, 0])

    return {  # frames without a face (NaN) left out
        "horizontal": float(np.nanmean((horizontal(gt) - horizontal(pred)) ** 2)),
        "vertical": float(np.nanmean((vertical(gt) - vertical(pred)) ** 2)),
        "mesh_l2": float(np.nanmean(((gt - pred) ** 2).sum(-1))),
    }
