"""Studies: many labelled falls over a design of variables, run as ``tentou sweep`` runs them
(docs/study-format.md). The dataset folder is the command's, byte for byte, for any thread
count; a stopped sweep continues with ``resume=True``."""
from __future__ import annotations

import csv
import os
from dataclasses import dataclass
from typing import Any, Callable, Dict, List, Optional, Union

import numpy as np

from . import _core
from .scenario import PathLike


@dataclass
class Sweep:
    """The result of :func:`sweep`."""

    status: str
    """'complete', or 'stopped' (by the callback or Ctrl-C; resume=True continues)"""
    output: str
    """the dataset folder: falls.csv, falls.schema.json, imu/, falls/"""
    threads: int
    progress: Optional[Dict[str, Any]]
    """the last report: done, total, resumed, failed, seconds"""

    def table(self) -> Dict[str, Union[np.ndarray, List[str]]]:
        """falls.csv as columns: float64 arrays where every value is a number (empty: NaN),
        lists of str otherwise."""
        with open(os.path.join(self.output, "falls.csv"), newline="") as f:
            rows = list(csv.reader(line for line in f if not line.startswith("#")))
        header, body = rows[0], rows[1:]
        out: Dict[str, Union[np.ndarray, List[str]]] = {}
        for j, name in enumerate(header):
            column = [row[j] for row in body]
            try:
                out[name] = np.array([float(v) if v else np.nan for v in column])
            except ValueError:
                out[name] = column
        return out


def sweep(study: PathLike, output: PathLike, *, threads: Optional[int] = None,
          resume: bool = False,
          callback: Optional[Callable[[Dict[str, Any]], Optional[bool]]] = None) -> Sweep:
    """Runs every fall of the study file ``study`` into the folder ``output`` with ``threads``
    workers (default: every core). ``callback(progress)`` is called after each batch of falls
    with done, total, resumed, failed and seconds; returning True stops the sweep there (as
    Ctrl-C does, which raises KeyboardInterrupt); ``resume=True`` continues a stopped or killed
    sweep of the same study. Errors in the study file raise :class:`tentou.Error` with
    file:line:col."""
    r = _core.sweep(os.fspath(study), os.fspath(output), int(threads or 0), bool(resume),
                    callback)
    return Sweep(status=r["status"], output=os.fspath(output), threads=r["threads"],
                 progress=r["progress"])
