"""snapshot(), restore() and state_hash(): going back to an earlier state gives
the run that never left it, statistics included."""

import pytest

import starling
from conftest import scenario_path


def short(conditions="realistic", count=8):
    return starling.load_scenario(scenario_path("dynamic_threat"),
                                  {"swarm.count": count, "duration": 1, "conditions": conditions})


def test_stepping_on_from_a_restored_snapshot_gives_the_unbroken_run():
    straight = starling.Simulation(short())
    straight.step(17)
    hash17 = straight.state_hash()
    summary = straight.run()

    sim = starling.Simulation(short(), threads=2)
    sim.step(17)
    state = sim.snapshot()
    assert state.step_index == 17
    assert state.hash == hash17 == sim.state_hash()
    sim.step(11)  # a branch that is then abandoned
    assert sim.state_hash() != hash17
    sim.restore(state)
    assert sim.step_index == 17 and sim.state_hash() == hash17
    assert sim.run() == summary  # the abandoned steps left nothing in the statistics


def test_one_snapshot_restores_into_another_simulation_of_the_scenario():
    a = starling.Simulation(short())
    a.step(5)
    b = starling.Simulation(short())
    b.restore(a.snapshot())
    a.step(9)
    b.step(9)
    assert a.state_hash() == b.state_hash()


def test_restore_is_refused_while_recording_and_for_another_scenario(tmp_path):
    sim = starling.Simulation(short())
    start = sim.snapshot()
    sim.record(str(tmp_path / "run"))
    sim.step(2)
    with pytest.raises(starling.InputError, match="recorded"):
        sim.restore(start)
    other = starling.Simulation(short(count=9))
    with pytest.raises(starling.InputError, match="not one of scenario"):
        other.restore(start)
