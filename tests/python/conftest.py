"""Shared pytest options: case counts and seeds of the randomized tests (small in CI, large on demand)."""

from __future__ import annotations

import pytest


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("landguide")
    group.addoption("--parity-cases", type=int, default=12_000,
                    help="random states per surface in the C++-vs-reference parity test (default 12000)")
    group.addoption("--robustness-cases", type=int, default=50_000,
                    help="cases in the extreme/non-finite input test (default 50000; 1000000 on demand)")
    group.addoption("--seed", type=int, default=20261214, help="seed of the randomized tests")


@pytest.fixture
def parity_cases(request: pytest.FixtureRequest) -> int:
    return int(request.config.getoption("--parity-cases"))


@pytest.fixture
def robustness_cases(request: pytest.FixtureRequest) -> int:
    return int(request.config.getoption("--robustness-cases"))


@pytest.fixture
def seed(request: pytest.FixtureRequest) -> int:
    return int(request.config.getoption("--seed"))
