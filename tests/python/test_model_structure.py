"""<ModelStructure> against the FMU's behaviour: a master orders its calls (and finds algebraic
loops) from the declared dependencies, so an undeclared one is a silent error in the coupled
system, and a declared one that does not exist costs the master a loop it does not have.

For each input, with the bearing stepped once and then held (no step), the input is changed
and every output re-read: the outputs that change must be exactly the ones whose `dependencies`
name that input. Two kinds of dependency are conditional and are tested where they hold:
`wheelRailForce.input` acts only with wheelRail.mode = external, `trackIrregularity` only with
the Hertz wheel-rail law; and the Boolean `wheelRailContactLost` changes only when the change
crosses the loss of contact, so it is checked to be declared, not to flip.
"""

from __future__ import annotations

import math

import pytest

from fmu_driver import initialize, open_slave

# A small but clearly valid change of each input (SI units, inside the declared ranges).
PERTURBATION = {
    "shaftSpeed": 1.0,
    "carBodyLoad": 1000.0,
    "frameDisplacement.y": 1e-5,
    "frameDisplacement.z": 1e-5,
    "frameVelocity.y": 1e-3,
    "frameVelocity.z": 1e-3,
    "trackIrregularity": 1e-6,
    "trackIrregularityRate": 1e-3,
    "wheelRailForce.input": 1000.0,
}


def _declared(model_description):
    """{output name: set of input names it depends on}."""
    return {
        unknown.variable.name: {v.name for v in (unknown.dependencies or [])}
        for unknown in model_description.outputs
    }


def _changed_outputs(unzipdir, model_description, input_name, parameters):
    variables = {v.name: v for v in model_description.modelVariables}
    outputs = [v for v in model_description.modelVariables if v.causality == "output"]
    reals = [v for v in outputs if v.type == "Real"]
    booleans = [v for v in outputs if v.type == "Boolean"]
    slave = open_slave(unzipdir, model_description, logging_on=False)
    try:
        slave.setupExperiment(startTime=0.0)
        slave.enterInitializationMode()
        for name, value in parameters.items():
            v = variables[name]
            (slave.setInteger if v.type in ("Integer", "Enumeration") else slave.setReal)(
                [v.valueReference], [value])
        if parameters.get("wheelRail.mode") == 2:
            slave.setReal([variables["wheelRailForce.input"].valueReference], [29975.0])
        slave.exitInitializationMode()
        slave.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-4)
        before = slave.getReal([v.valueReference for v in reals])
        before_b = slave.getBoolean([v.valueReference for v in booleans])
        vr = variables[input_name].valueReference
        (value,) = slave.getReal([vr])
        slave.setReal([vr], [value + PERTURBATION[input_name]])
        after = slave.getReal([v.valueReference for v in reals])
        after_b = slave.getBoolean([v.valueReference for v in booleans])
    finally:
        slave.terminate()
        slave.freeInstance()
    changed = {v.name for v, a, b in zip(reals, before, after) if not (a == b or (math.isnan(a) and math.isnan(b)))}
    changed |= {v.name for v, a, b in zip(booleans, before_b, after_b) if a != b}
    return changed


# Where each input acts: the wheel-rail force input in the external wheel-rail mode, the track
# inputs with track.source = external; the others in the default configuration.
CONFIGURATION = {
    "wheelRailForce.input": {"wheelRail.mode": 2},
    "trackIrregularity": {"track.source": 4},
    "trackIrregularityRate": {"track.source": 4},
}


@pytest.mark.parametrize("input_name", sorted(PERTURBATION))
def test_an_input_changes_exactly_its_declared_dependents(unzipdir, model_description, input_name):
    declared = _declared(model_description)
    parameters = CONFIGURATION.get(input_name, {})
    changed = _changed_outputs(unzipdir, model_description, input_name, parameters)
    expected = {name for name, inputs in declared.items() if input_name in inputs}
    # A Boolean flips only across a threshold: declared, but not expected to flip here.
    expected -= {"wheelRailContactLost"}
    assert changed == expected, (
        f"{input_name}: changed but not declared {sorted(changed - expected)}; "
        f"declared but unchanged {sorted(expected - changed)}")


def test_every_output_and_calculated_parameter_is_an_initial_unknown(model_description):
    """FMI 2.0 §2.2.8: InitialUnknowns lists the outputs and calculated parameters (this FMU
    has no continuous states exposed), no more and no fewer, each with all knowns as its
    dependencies (no `dependencies` attribute)."""
    required = {
        v.name
        for v in model_description.modelVariables
        if v.causality in ("output", "calculatedParameter")
    }
    listed = {u.variable.name for u in model_description.initialUnknowns}
    assert listed == required
    assert all(u.dependencies is None or len(u.dependencies) == 0 for u in model_description.initialUnknowns)
    assert {u.variable.name for u in model_description.outputs} == {
        v.name for v in model_description.modelVariables if v.causality == "output"}
