"""The evolution of ``tentou evolve``: the GA that finds the reflex (kp and target angle of
every DOF) minimising the damage of a scenario's fall. Same problem, same fingerprint and same
checkpoint format as the command, so a run can be started in one and resumed in the other;
results are bit-identical for any thread count."""
from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Callable, List, NamedTuple, Optional, Union

import numpy as np

from . import _core
from .model import Control
from .scenario import PathLike, Scenario


class Generation(NamedTuple):
    """One generation's numbers: a row of fitness.csv, plus the best so far and the invalid."""

    generation: int
    best: float
    mean: float
    worst: float
    std: float
    evaluations: int
    seconds: float
    best_ever: float
    invalid: int


@dataclass
class Evolution:
    """The result of :func:`evolve`."""

    status: str
    """'complete', or 'stopped' (by the callback or Ctrl-C; resumable from the checkpoint)"""
    best_fitness: float
    """the lowest damage D found"""
    best_genes: np.ndarray
    """its genome: ndof kp values (N m/rad), then ndof targets (rad)"""
    best_control: Control
    """the scenario's control with the best genome's kp and targets"""
    initial_fitness: Optional[float]
    """the best of generation 0 (None when resumed past it)"""
    initial_genes: Optional[np.ndarray]
    progress: List[Generation]
    """one entry per generation run by this call"""
    generation: int
    """generations completed"""
    evaluations: int
    threads: int


def genes_to_control(scenario: Scenario, genes: np.ndarray) -> Control:
    """The scenario's control with a genome's kp and targets (target rates 0)."""
    return Control._wrap(_core.fitness_control(scenario._core,
                                               np.ascontiguousarray(genes, dtype=np.float64)),
                         scenario.model)


def control_to_genes(scenario: Scenario, control: Control) -> np.ndarray:
    """The genome of a control (its kp and targets)."""
    return np.frombuffer(_core.fitness_genes(scenario._core, control._core), dtype=np.float64)


def gene_bounds(scenario: Scenario):
    """(lo, hi, log_scale) of every gene: kp on a log scale within the scenario's kp range,
    targets within each DOF's range."""
    lo, hi, logs = _core.fitness_bounds(scenario._core)
    return (np.frombuffer(lo, dtype=np.float64), np.frombuffer(hi, dtype=np.float64),
            np.frombuffer(logs, dtype=np.uint8).astype(bool))


def evolve(scenario: Union[PathLike, Scenario], *, ranges: Optional[PathLike] = None,
           population: Optional[int] = None, generations: Optional[int] = None,
           seed: Optional[int] = None, threads: Optional[int] = None,
           tournament: Optional[int] = None, crossover: Optional[str] = None,
           sbx_eta: Optional[float] = None, blx_alpha: Optional[float] = None,
           crossover_prob: Optional[float] = None, mutation_eta: Optional[float] = None,
           mutation_prob: Optional[float] = None, elites: Optional[int] = None,
           ga_file: Optional[PathLike] = None, checkpoint: Optional[PathLike] = None,
           resume: bool = False,
           callback: Optional[Callable[[Generation], Optional[bool]]] = None) -> Evolution:
    """Evolves the reflex of ``scenario`` (a path or a loaded :class:`Scenario`).

    The GA parameters default as in ``tentou evolve`` (population 30, 500 generations, seed 1,
    every core), then ``ga_file`` (YAML, docs/evolve.md), then the arguments given here.
    ``checkpoint``: a file saved atomically after every generation; with ``resume`` the run
    continues from it bit-identically. ``callback(generation)`` is called after each
    generation; returning True stops the run there (as Ctrl-C does, which raises
    KeyboardInterrupt after the checkpoint is saved)."""
    if not isinstance(scenario, Scenario):
        scenario = Scenario.load(scenario, ranges)
    elif ranges is not None:
        raise ValueError("ranges applies to a scenario path, not to a loaded Scenario")
    params = {k: v for k, v in dict(
        population=population, generations=generations, seed=seed, threads=threads,
        tournament=tournament, crossover=crossover, sbx_eta=sbx_eta, blx_alpha=blx_alpha,
        crossover_prob=crossover_prob, mutation_eta=mutation_eta, mutation_prob=mutation_prob,
        elites=elites).items() if v is not None}
    wrapped = None
    if callback is not None:
        def wrapped(row: tuple) -> Optional[bool]:
            return callback(Generation(*row))
    r = _core.evolve(scenario._core, params,
                     None if ga_file is None else os.fspath(ga_file),
                     None if checkpoint is None else os.fspath(checkpoint), bool(resume), wrapped)
    best = np.frombuffer(r["best_genes"], dtype=np.float64)
    initial = r["initial"]
    return Evolution(
        status=r["status"], best_fitness=r["best_fitness"], best_genes=best,
        best_control=genes_to_control(scenario, best),
        initial_fitness=None if initial is None else initial[0],
        initial_genes=None if initial is None else np.frombuffer(initial[1], dtype=np.float64),
        progress=[Generation(*row) for row in r["progress"]], generation=r["generation"],
        evaluations=r["evaluations"], threads=r["threads"])
