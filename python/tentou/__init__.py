"""tentou (転倒, "a fall"): simulates how a human body falls and evolves the reflex that hurts
least -- the Python binding of the tentou C library.

    import tentou
    fall = tentou.fall("models/scenarios/paper-push.yaml")
    fall.report["damage"], fall.head_height          # the report as a dict, arrays per frame

Objects: :class:`Model` (a body), :class:`Scenario` (an experiment), :class:`State` (q, v and
link poses as numpy views), :class:`Control` (PD toward a keyframe), :class:`Damage`;
:func:`fall`, :func:`evolve` and :func:`sweep` run what ``tentou fall``, ``tentou evolve`` and
``tentou sweep`` run. Errors are
:class:`Error` subclasses whose str() is 'file:line:col: error: message'. The Gymnasium
environments are in :mod:`tentou.gym` (``pip install tentou[gym]``)."""
from ._core import (ArgumentError, Error, FileError, ModelError, NonFiniteError,
                    OutOfMemoryError, ParseError, SchemaError)
from ._core import version as __version__
from .evolution import (Evolution, Generation, control_to_genes, evolve, gene_bounds,
                        genes_to_control)
from .model import Contact, Control, Damage, Force, Model, Push, State
from .scenario import Fall, Scenario, fall
from .study import Sweep, sweep

__all__ = [
    "ArgumentError", "Contact", "Control", "Damage", "Error", "Evolution", "Fall", "FileError",
    "Force", "Generation", "Model", "ModelError", "NonFiniteError", "OutOfMemoryError", "ParseError",
    "Push", "Scenario", "SchemaError", "State", "Sweep", "control_to_genes", "evolve", "fall",
    "gene_bounds", "genes_to_control", "sweep", "__version__",
]
