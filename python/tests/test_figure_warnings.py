"""A figure's text that cannot fit is cut with a warning in Python too, as the CLI warns."""
import warnings

import psoplan


def test_a_title_too_long_for_the_page_warns():
    world = psoplan.World(["POLYGON((1 1, 2 1, 2 2, 1 2, 1 1))"], robot_radius=0.2)
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        world.svg(title="a title far too long for one page " * 40)
    assert any(issubclass(w.category, psoplan.InputWarning) and "title" in str(w.message) for w in seen), \
        [str(w.message) for w in seen]
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a title that fits: no warning
        world.svg(title="env1")
