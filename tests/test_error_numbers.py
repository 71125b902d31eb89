"""Error messages print numbers as given (the shortest text that reads back as the same value), never
C's fixed six decimals: 1e-07 stays 1e-07, not 0.000000, and 0.25 stays 0.25, not 0.250000."""

import re

import pytest

import gridnav


def _message(fn) -> str:
    with pytest.raises((ValueError, IndexError)) as info:
        fn()
    return str(info.value)


@pytest.mark.parametrize("call, shown", [
    (lambda: gridnav.SensorModel(-1e-07, -0.7), "l_occ=-1e-07, l_free=-0.7"),
    (lambda: gridnav.SensorModel.from_probabilities(1.0000001, 0.2), "got 1.0000001"),
    (lambda: gridnav.inflate_obstacles(gridnav.OccupancyGrid(gridnav.GridGeometry(3, 3)), -0.25), "got -0.25"),
    (lambda: gridnav.cast_ray(gridnav.GridGeometry(3, 3), (10.5, 1e-07), (1.0, 0.0), 5.0),
     "origin (10.5, 1e-07) lies outside the 3 x 3 grid"),
    (lambda: gridnav.cast_ray(gridnav.GridGeometry(3, 3), (1.0, 1.0), (1.0, 0.0), -0.125), "got -0.125"),
])
def test_numbers_in_messages_read_back_as_given(call, shown):
    message = _message(call)
    assert shown in message, message
    assert not re.search(r"\d\.\d{6}\b", message), message
