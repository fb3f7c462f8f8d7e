"""Shared validators: messages name the field, the value and what is allowed."""

from __future__ import annotations

import pytest

from genevakit.errors import DesignError, ParameterError
from genevakit.validation import choice, known_keys, number


@pytest.mark.parametrize("value, kw, fragment", [
    (True, {}, "a number"), ("1", {}, "a number"), (float("inf"), {}, "finite"),
    (0.0, {"positive": True}, "positive"), (-1, {"nonneg": True}, ">= 0"),
    (0.5, {"minimum": 1.0}, ">= 1"),
])
def test_number_rejects(value: object, kw: dict, fragment: str) -> None:
    with pytest.raises(ParameterError, match=fragment) as info:
        number("k_N_per_m", value, **kw)
    assert info.value.field == "k_N_per_m" and info.value.value is value


def test_number_accepts_and_optional() -> None:
    assert number("x", 3) == 3.0 and isinstance(number("x", 3), float)
    assert number("x", None, optional=True) is None
    with pytest.raises(DesignError):
        number("x", "a", error=DesignError)


def test_choice_and_keys() -> None:
    assert choice("model", "impact", ["impact", "flores"]) == "impact"
    with pytest.raises(ParameterError, match="one of 'impact', 'flores'"):
        choice("model", "hertz", ["impact", "flores"])
    with pytest.raises(ParameterError, match="dynamics.stifness"):
        known_keys("dynamics", {"stifness": 1}, ["stiffness"])


def test_an_empty_table_gives_the_shared_validated_defaults() -> None:
    # frozen parameters: one default instance serves every design without a table, equal to
    # the defaults validated anew
    import dataclasses

    from genevakit.cad.parameters import CadParameters
    from genevakit.dynamics.parameters import DynamicsParameters
    from genevakit.validation import field_names

    a, b = DynamicsParameters.from_mapping({}), DynamicsParameters.from_mapping({})
    assert a is b and a == DynamicsParameters()
    assert CadParameters.from_section({}) is CadParameters.from_section(None) == CadParameters()
    with pytest.raises(dataclasses.FrozenInstanceError):
        a.tolerance = 1.0  # type: ignore[misc]
    assert DynamicsParameters.from_mapping({"tolerance": 1e-5}).tolerance == 1e-5
    assert field_names(CadParameters) == tuple(f.name for f in dataclasses.fields(CadParameters))
