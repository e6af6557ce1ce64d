"""What one run is: everything its process needs, as JSON, and a stable id."""

from __future__ import annotations

import hashlib
import itertools
import json
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

from tampbench.approaches.registry import DEFAULT_APPROACH
from tampbench.config.experiment_config import ExperimentConfig
from tampbench.config.problem import ProblemFile
from tampbench.config.settings import Limits
from tampbench.errors import ConfigError, InstanceGenerationError
from tampbench.interface.settings import InterfaceSettings


@dataclass(frozen=True)
class RunRequest:
    run_id: str
    problem: str
    domain: str
    instance: dict[str, Any]
    instance_seed: int
    planner_seed: int
    task_planner: str
    motion_planner: str
    limits: Limits
    interface: InterfaceSettings
    variant: str = ""
    approach: str = DEFAULT_APPROACH

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @staticmethod
    def from_dict(data: dict[str, Any]) -> RunRequest:
        return RunRequest(
            **{
                **data,
                "limits": Limits(**data["limits"]),
                "interface": InterfaceSettings(**data["interface"]),
            }
        )


def _identity(
    problem: str,
    spec: dict[str, Any],
    instance_seed: Any,
    planner_seed: Any,
    task_planner: str,
    motion_planner: str,
    limits: Limits,
    interface: InterfaceSettings,
    approach: str,
) -> str:
    """What a run id digests: everything that decides the run, as sorted JSON."""
    return json.dumps(
        {
            "problem": problem,
            "approach": approach,
            "spec": spec,
            "instance_seed": instance_seed,
            "planner_seed": planner_seed,
            "task_planner": task_planner,
            "motion_planner": motion_planner,
            "limits": asdict(limits),
            "interface": {
                key: value
                for key, value in asdict(interface).items()
                if not (key in SINCE and SINCE[key] == value)
            },
        },
        sort_keys=True,
        default=str,
    )


# interface settings added after run ids were first given, with the value every earlier run had: a
# run with that value keeps the id it had then (results folders of earlier versions resume)
SINCE = {"backjumping": False}

_INSTANCE_SEED, _PLANNER_SEED = "\x00instance-seed\x00", "\x00planner-seed\x00"


class RunIds:
    """The run ids of one problem and planner setting for any seeds: the JSON identity is encoded
    once with the seeds left as marks, and each id fills them in (the same text, so the same id,
    as `_identity` of the seeds; 10^5 ids of a sweep in a fraction of a second)."""

    def __init__(
        self,
        problem: str,
        spec: dict[str, Any],
        task_planner: str,
        motion_planner: str,
        limits: Limits,
        interface: InterfaceSettings,
        approach: str = DEFAULT_APPROACH,
    ) -> None:
        text = _identity(
            problem,
            spec,
            _INSTANCE_SEED,
            _PLANNER_SEED,
            task_planner,
            motion_planner,
            limits,
            interface,
            approach,
        )
        instance_mark, planner_mark = json.dumps(_INSTANCE_SEED), json.dumps(_PLANNER_SEED)
        # the keys are sorted, so "instance_seed" comes before "planner_seed", each once
        before, _, rest = text.partition(instance_mark)
        middle, _, after = rest.partition(planner_mark)
        if not after or instance_mark in rest or planner_mark in after:
            raise ValueError("a run's settings hold the marks of its seeds")
        self._parts = (before, middle, after)
        self._name = f"{problem}-s{{}}-p{{}}-{approach}-{task_planner}-{motion_planner}-{{}}"

    def identity(self, instance_seed: int, planner_seed: int) -> str:
        before, middle, after = self._parts
        return f"{before}{instance_seed}{middle}{planner_seed}{after}"

    def __call__(self, instance_seed: int, planner_seed: int) -> str:
        digest = hashlib.sha256(self.identity(instance_seed, planner_seed).encode()).hexdigest()[:10]
        return self._name.format(instance_seed, planner_seed, digest)


def build_requests(
    problem: ProblemFile,
    variant: str,
    instance_seeds: Sequence[int],
    planner_seeds: Sequence[int],
    task_planners: Sequence[str],
    motion_planners: Sequence[str],
    limits: Limits,
    interface: InterfaceSettings,
    approaches: Sequence[str] = (DEFAULT_APPROACH,),
) -> list[RunRequest]:
    """The grid of runs of one problem (variant); each instance is generated once per seed."""
    spec_dict = problem.spec.to_dict()
    requests = []
    ids: dict[tuple[str, str, str], RunIds] = {}
    for seed in instance_seeds:
        try:
            instance = problem.domain.generate(problem.spec, seed).to_dict()
        except (ConfigError, InstanceGenerationError) as error:
            if getattr(error, "source", None):
                raise
            raise ConfigError(f"instance seed {seed}: {error}", source=problem.source or None) from None
        for approach, planner_seed, task_planner, motion_planner in itertools.product(
            approaches, planner_seeds, task_planners, motion_planners
        ):
            key = (approach, task_planner, motion_planner)
            if key not in ids:
                ids[key] = RunIds(
                    problem.name, spec_dict, task_planner, motion_planner, limits, interface, approach
                )
            requests.append(
                RunRequest(
                    run_id=ids[key](seed, planner_seed),
                    problem=problem.name,
                    domain=problem.domain.name,
                    instance=instance,
                    instance_seed=seed,
                    planner_seed=planner_seed,
                    task_planner=task_planner,
                    motion_planner=motion_planner,
                    limits=limits,
                    interface=interface,
                    variant=variant,
                    approach=approach,
                )
            )
    return requests


def requests_of(config: ExperimentConfig) -> list[RunRequest]:
    """Every run of an experiment grid: its problem variants x seeds x approaches x planners, in
    that order; the same run named twice (duplicate problems or seeds) is refused."""
    requests: list[RunRequest] = []
    for variant in config.variants:
        requests += build_requests(
            variant.problem,
            variant.variant,
            variant.instance_seeds,
            config.planner_seeds,
            config.task_planners,
            config.motion_planners,
            config.limits,
            config.interface,
            config.approaches,
        )
    ids = [r.run_id for r in requests]
    if len(set(ids)) != len(ids):
        raise ConfigError(
            f"the {config.kind} names the same run twice (duplicate problems or seeds)",
            source=str(config.source),
        )
    return requests
