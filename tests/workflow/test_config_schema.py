"""The study schema is generated from the registries and the vocabulary, and names file and key."""

import jsonschema
import pytest

from lasmp import config_schema, studies
from lasmp.geometries import GEOMETRIES
from lasmp.params import vocabulary
from lasmp.params.vocabulary import Parameter
from lasmp.studies.origami_cycle import pattern_names


def kind_properties(schema, kind):
    """The properties the schema gives a study of ``kind`` (its branch)."""
    (branch,) = [b for b in schema["allOf"] if b["if"]["properties"]["kind"]["const"] == kind]
    return branch["then"]["properties"]


def test_schema_lists_come_from_the_registries():
    schema = config_schema.study_schema()
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["properties"]["kind"]["enum"] == list(studies.KINDS)
    radius, cycle = kind_properties(schema, "temporary_radius"), kind_properties(schema, "origami_cycle")
    assert radius["geometry"]["else"]["enum"] == [g for g in GEOMETRIES if GEOMETRIES[g].family == "inflation"]
    assert cycle["patterns"]["else"]["enum"] == list(pattern_names())
    for k in studies.KINDS:
        assert kind_properties(schema, k)["sweep"]["propertyNames"]["enum"] == list(studies.kind(k).sweepable())
    sweepable = {n for k in studies.KINDS for n in studies.kind(k).sweepable()}
    assert {"Ri", "sigma0", "T", "depth", "ri", "Kstar"} <= sweepable
    assert "schedule" not in sweepable  # not a number


def test_a_newly_declared_parameter_is_in_the_schema_without_an_edit(monkeypatch):
    p = Parameter("eta_test", "1", "a test parameter", family="photochemistry", default=0.5, lower=0.0,
                  cases=("cylinder", "ball"))
    monkeypatch.setitem(vocabulary.QUANTITIES, p.name, p)
    props = kind_properties(config_schema.study_schema(), "temporary_radius")
    assert "eta_test" in props["sweep"]["propertyNames"]["enum"]
    assert "eta_test" in props["fixed"]["propertyNames"]["enum"]


@pytest.mark.parametrize(
    "study, words",
    [
        ({"kind": "temporary_radius", "sweep": {"sigma_0": [1.0]}}, ["sweep", "'sigma_0' is not one of", "'sigma0'"]),
        ({"kind": "temporary_radius", "sweep": {"T": {"start": 1, "stop": 2, "num": 3, "spacing": "logarithmic"}}},
         ["sweep.T.spacing", "'logarithmic' is not one of ['linear', 'log']"]),
        ({"kind": "origami_cycle", "geometry": "ball"}, ["'geometry'"]),
        ({"kind": "temporary_radius", "sweep": {"T": 600.0}},
         ["sweep.T: 600.0 is not a list of values or a range {start, stop, num, spacing}", "fixed: {T: 600.0}"]),
        ({"kind": "temporary_radii"}, ["kind", "'temporary_radii' is not one of"]),
        ({"sweep": {}}, ["'kind' is a required property"]),
        (None, ["empty or not a mapping"]),
        ([1, 2], ["not a mapping"]),
    ],
)
def test_validate_study_names_file_study_and_key(study, words):
    with pytest.raises(ValueError) as err:
        config_schema.validate_study("x", study, "config/sweeps/x.yaml")
    text = str(err.value)
    assert text.startswith("config/sweeps/x.yaml: study 'x'")
    for w in words:
        assert w in text
