//! TEMPORARY API STUB — replaced by the real dynamics in the next commits. Public API is final.

use serde::{Deserialize, Serialize};

use super::error::ModelError;
use super::frequencies::Frequencies;
use super::parameters::{Derived, Inputs, MAX_ROLLERS, Parameters};

/// Motion of a ring centre in (y, z) [m, m/s, m/s²].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RingMotion {
    pub displacement: [f64; 2],
    pub velocity: [f64; 2],
    pub acceleration: [f64; 2],
}

/// Everything observable at a communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Outputs {
    pub outer_ring: RingMotion,
    pub inner_ring: RingMotion,
    pub wheel_rail_force: f64,
    pub wheel_rail_contact_lost: bool,
    pub support_force: [f64; 2],
    pub cage_speed: f64,
    pub friction_torque: f64,
    pub minimum_roller_gap: f64,
    pub roller_inner_load: [f64; MAX_ROLLERS],
    pub roller_outer_load: [f64; MAX_ROLLERS],
    pub roller_azimuth: [f64; MAX_ROLLERS],
    pub frequencies: Frequencies,
}

/// Plain-data snapshot of a model (for FMU state get/set/serialize).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelSnapshot {
    parameters: Parameters,
    inputs: Inputs,
    state: Vec<f64>,
}

pub struct Model {
    parameters: Parameters,
    derived: Derived,
    inputs: Inputs,
    state: Vec<f64>,
    rhs_evaluations: u64,
}

impl Model {
    pub fn new(parameters: Parameters, inputs: Inputs) -> Result<Model, ModelError> {
        inputs.validate()?;
        let derived = parameters.derive(inputs.car_body_load)?;
        Ok(Model {
            parameters,
            derived,
            inputs,
            state: vec![0.0; 4],
            rhs_evaluations: 0,
        })
    }
    pub fn parameters(&self) -> &Parameters {
        &self.parameters
    }
    pub fn derived(&self) -> &Derived {
        &self.derived
    }
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), ModelError> {
        inputs.validate()?;
        self.inputs = inputs;
        Ok(())
    }
    pub fn advance(&mut self, step: f64) -> Result<(), ModelError> {
        let n = (step / self.parameters.substep_size).ceil() as u64;
        self.rhs_evaluations += 4 * n;
        self.state[0] += step * self.inputs.shaft_speed;
        Ok(())
    }
    pub fn outputs(&self) -> Outputs {
        Outputs {
            outer_ring: RingMotion::default(),
            inner_ring: RingMotion {
                displacement: [0.0, self.state[0]],
                ..Default::default()
            },
            wheel_rail_force: self.derived.static_wheel_load,
            wheel_rail_contact_lost: false,
            support_force: [0.0; 2],
            cage_speed: 0.0,
            friction_torque: 0.0,
            minimum_roller_gap: 0.0,
            roller_inner_load: [0.0; MAX_ROLLERS],
            roller_outer_load: [0.0; MAX_ROLLERS],
            roller_azimuth: [0.0; MAX_ROLLERS],
            frequencies: Frequencies::new(&self.parameters, self.inputs.shaft_speed),
        }
    }
    pub fn rhs_evaluations(&self) -> u64 {
        self.rhs_evaluations
    }
    pub fn contact_loss_count(&self) -> u64 {
        0
    }
    pub fn snapshot(&self) -> ModelSnapshot {
        ModelSnapshot {
            parameters: self.parameters.clone(),
            inputs: self.inputs,
            state: self.state.clone(),
        }
    }
    pub fn restore(snapshot: ModelSnapshot) -> Result<Model, ModelError> {
        let mut model = Model::new(snapshot.parameters, snapshot.inputs)?;
        model.state = snapshot.state;
        Ok(model)
    }
}
