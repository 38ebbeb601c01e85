"""fracdem's exceptions: bad input, an unstable run, a particle that left the domain."""
from collections import namedtuple

#: One problem in the input: where (the file, its line and column, 1-based; the key path, e.g.
#: ``"insert[0].count"``, where the check knows it: for a scenario given as a dict, the key alone)
#: and what is wrong (and what would be right).
Problem = namedtuple("Problem", "file line column key message")
Problem.__str__ = lambda p: (f"{p.file}:{p.line}:{p.column}: {p.message}" if p.line else
                             f"{p.key}: {p.message}" if p.key is not None else f"{p.file}: {p.message}")


class ScenarioError(ValueError):
    """Input that cannot be used (a scenario, a particle file, a checkpoint). ``problems`` lists
    every problem found, located; ``str()`` gives them one per line, as the CLI prints them."""

    def __init__(self, message, problems):
        # (file, line, column, key, message): the key where the check knows it, kept for dicts
        self.problems = [p if isinstance(p, Problem) else Problem(p[0], p[1] or None, p[2] or None, p[3] or None, p[4])
                         for p in problems]
        super().__init__(message)


class UnstableError(RuntimeError):
    """The run became unstable (values not finite, or an overlap beyond the model's limit). The
    simulation is left as it was at the start of the failing step."""


class LeftDomainError(RuntimeError):
    """A particle's centre left a bounded domain that stops the run (``domain.outside: stop``).
    ``id`` is the particle's; the simulation is at the end of the step in which it left."""

    def __init__(self, message, id):
        self.id = id
        super().__init__(message)
