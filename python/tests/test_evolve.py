"""An evolution from Python is that of `tentou evolve`: the same rows of fitness.csv and the
same best genome, bit for bit, whatever the thread counts."""
from pathlib import Path

import numpy as np

import tentou
from conftest import SCENARIO, exact, read_csv


def read_genome(path):
    """fitness and genes of a genome file (hex floats: exact)."""
    lines = Path(path).read_text().split("\n")
    fit = next(float.fromhex(l.split()[1]) for l in lines if l.startswith("fitness "))
    start = next(i for i, l in enumerate(lines) if l.startswith("fitness ")) + 1
    return fit, np.array([float.fromhex(l) for l in lines[start:] if l.strip()])


def test_evolve_matches_cli(cli, tmp_path):
    cli("evolve", SCENARIO, "--pop", 4, "--gens", 1, "--seed", 3, "--threads", 2, "-o", tmp_path)
    seen = []
    ev = tentou.evolve(SCENARIO, population=4, generations=1, seed=3, threads=1,
                       callback=seen.append)
    assert ev.status == "complete" and ev.generation == 1 and len(seen) == 2
    _, rows = read_csv(tmp_path / "fitness.csv")
    assert len(rows) == len(ev.progress) == 2
    for row, g in zip(rows, ev.progress):
        assert int(row[0]) == g.generation and int(row[5]) == g.evaluations
        assert np.array_equal(exact(row[1:5]), [g.best, g.mean, g.worst, g.std])
    fit, genes = read_genome(tmp_path / "initial-best.genome")   # generation 0's best, exact
    assert fit == ev.initial_fitness and np.array_equal(genes, ev.initial_genes)
    summary = (tmp_path / "summary.yaml").read_text()
    final = next(l for l in summary.splitlines() if l.startswith("final_damage:"))
    assert float(final.split()[1]) == ev.best_fitness                # %.17g: exact
    # the best genome's fall is the best fitness
    assert tentou.fall(SCENARIO, control=ev.best_control).report["damage"] == ev.best_fitness


def test_evolve_stops_and_resumes(tmp_path):
    ck = tmp_path / "run.ga"
    sc = tentou.Scenario.load(SCENARIO)
    first = tentou.evolve(sc, population=4, generations=2, seed=5, threads=2, checkpoint=ck,
                          callback=lambda g: g.generation == 0)
    assert first.status == "stopped" and first.generation == 0
    rest = tentou.evolve(sc, population=4, generations=2, seed=5, threads=1, checkpoint=ck,
                         resume=True)
    whole = tentou.evolve(sc, population=4, generations=2, seed=5, threads=2)
    assert rest.generation == 2 and rest.initial_fitness is None
    assert rest.best_fitness == whole.best_fitness
    assert np.array_equal(rest.best_genes, whole.best_genes)
    lo, hi, logs = tentou.gene_bounds(sc)
    assert ((lo <= whole.best_genes) & (whole.best_genes <= hi)).all()
    assert logs[:sc.model.ndof].all() and not logs[sc.model.ndof:].any()
    assert np.array_equal(tentou.control_to_genes(sc, whole.best_control), whole.best_genes)
