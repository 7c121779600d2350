"""The lights' shadow fields (format 1.1): read, validated with one-line errors, written back."""
from __future__ import annotations

import pytest

from s25d.errors import S25DFormatError
from s25d.io.archive import load_document, save_document
from s25d.io.document_json import document_from_json, document_to_json
from s25d.model.document import Document, Light, with_lights

MINIMAL = {"format_version": "1.1", "key_views": [{"id": "front"}], "parts": []}


def with_light(**fields) -> dict:
    return {**MINIMAL, "lights": [{"id": "key", **fields}]}


def test_a_light_casts_no_shadow_unless_it_says_so():
    light = document_from_json(with_light()).lights[0]
    assert (light.cast_shadows, light.shadow_softness, light.shadow_strength) == (False, 0.3, 1.0)
    assert "cast_shadows" not in document_to_json(document_from_json(with_light()))["lights"][0]


def test_shadow_fields_survive_a_save_and_a_load(tmp_path):
    doc = Document(lights=[Light("key", (0.3, 0.8, 0.5), cast_shadows=True, shadow_softness=0.65, shadow_strength=0.4),
                           Light("fill", (-0.5, 0.1, 0.9))])
    path = tmp_path / "lit.s25d"
    save_document(doc, path)
    key, fill = load_document(path).lights
    assert (key.cast_shadows, key.shadow_softness, key.shadow_strength) == (True, 0.65, 0.4)
    assert (fill.cast_shadows, fill.shadow_softness, fill.shadow_strength) == (False, 0.3, 1.0)


@pytest.mark.parametrize("fields, message", [
    ({"cast_shadows": 1}, "file: lights[0].cast_shadows: must be true or false, got the number 1"),
    ({"shadow_softness": -0.1}, "file: lights[0].shadow_softness: -0.1 is out of range [0, 1]"),
    ({"shadow_strength": 1.5}, "file: lights[0].shadow_strength: 1.5 is out of range [0, 1]"),
    ({"shadow_strength": "full"}, "file: lights[0].shadow_strength: must be a number, got a string"),
])
def test_bad_shadow_fields_are_one_line_errors_naming_the_field(fields, message):
    with pytest.raises(S25DFormatError) as error:
        document_from_json(with_light(**fields))
    assert str(error.value).replace("document.json: ", "") == message


def test_with_lights_replaces_the_lights_by_one_view_space_light_and_turns_shadows_on():
    doc = Document(lights=[Light("key"), Light("fill")], light_space="model")
    assert with_lights(doc) is doc
    one = with_lights(doc, light=(-1.0, 1.0, 1.0))
    assert [(light.direction, light.cast_shadows) for light in one.lights] == [((-1.0, 1.0, 1.0), False)] and one.light_space == "view"
    both = with_lights(doc, shadows=True)
    assert [light.cast_shadows for light in both.lights] == [True, True] and both.light_space == "model"
    assert [light.cast_shadows for light in doc.lights] == [False, False]  # the document is not changed
