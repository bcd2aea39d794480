//! Parameters (Table 1 of the paper as defaults) and the quantities derived from them; the
//! checks of every parameter and input, naming it.
//!
//! One unit system inside: SI, radians. Empirical formulas that are stated in mm and N in the
//! literature (Palmgren, Zhai) convert at this edge, each with a test at a literature point.

use serde::{Deserialize, Serialize};

use super::derived::Derived;
use super::error::ModelError;
use super::inputs::{Input, Inputs};
use super::parameter_names::Parameter;
use super::track::{MAX_TRACK_SAMPLES, TrackProfile, TrackSource, TrackSpec};

/// The largest roller count the interface supports (`roller[k].*` outputs exist for k = 1..=40).
pub const MAX_ROLLERS: usize = 40;

/// Gravitational acceleration g [m/s²]. 9.81 reproduces docs/model.md §4's P0 ≈ 29 975 N.
pub const GRAVITY: f64 = 9.81;

/// Bearing, housing, wheelset and integration parameters. Defaults are the paper's Table 1
/// (roller defects and track belong to other modules).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// Number of rollers N_b [-].
    pub roller_count: usize,
    /// Roller diameter d_b [m].
    pub roller_diameter: f64,
    /// Roller (effective contact) length l [m].
    pub roller_length: f64,
    /// Inner raceway diameter d_ri [m].
    pub inner_raceway_diameter: f64,
    /// Outer raceway diameter d_ro [m].
    pub outer_raceway_diameter: f64,
    /// Roller mass m_b [kg].
    pub roller_mass: f64,
    /// Mass of inner ring and half wheelset m_r [kg].
    pub inner_ring_mass: f64,
    /// Mass of outer ring and housing m_o [kg].
    pub outer_ring_mass: f64,
    /// Young's modulus E of rollers and rings [Pa].
    pub youngs_modulus: f64,
    /// Poisson's ratio ν [-].
    pub poisson_ratio: f64,
    /// Contact damping c_rr [N·s/m] (Eq. 4), used by [`ContactDampingModel::Constant`].
    pub contact_damping: f64,
    /// How contacts are damped: the paper's constant or a damping ratio of each contact.
    pub contact_damping_model: ContactDampingModel,
    /// Damping ratio ζ of each contact's linearised oscillator [-], used by
    /// [`ContactDampingModel::DampingRatio`].
    pub contact_damping_ratio: f64,
    /// Support stiffness k_o between housing and frame [N/m] (Eq. 26; Table 1 prints N·s/m).
    pub support_stiffness: f64,
    /// Support damping c_o [N·s/m] (Eq. 26).
    pub support_damping: f64,
    /// Wheel rolling radius R [m]: vehicle speed V = ω_i R and Zhai's G.
    pub wheel_radius: f64,
    /// Fixed RK4 substep h [s].
    pub substep_size: f64,
    /// Contact stiffness K_c [N/m^(10/9)]; 0 derives it from E, ν and l (Palmgren).
    pub contact_stiffness_override: f64,
    /// Wheel–rail contact constant G [m/N^(2/3)]; 0 derives it from the wheel radius (Zhai).
    pub wheel_rail_constant_override: f64,
    /// Static wheel load P0 [N]; 0 derives it from static consistency (support unloaded at rest).
    pub static_wheel_load_override: f64,
    /// Traction at the roller–race contacts (Eq. 6) on or off (off: frictionless, for checks).
    pub traction_enabled: bool,
    /// Azimuth θ_1 of roller 1 at t = 0, from +Y towards +Z [rad]; roller j sits at
    /// θ_1 + 2π(j−1)/N_b. The default π/2 puts roller 1 at the centre of the load zone.
    pub first_roller_azimuth: f64,
    /// Width W_d of the outer-race defect [m]; 0 = no defect (Eqs. 14–18).
    pub outer_race_defect_width: f64,
    /// Angular position φ0 where the outer-race defect zone starts, from +Y towards +Z [rad];
    /// the zone extends towards +θ. Fixed in space.
    pub outer_race_defect_position: f64,
    /// Width W_d of the inner-race defect [m]; 0 = no defect.
    pub inner_race_defect_width: f64,
    /// Angular position φ0 of the inner-race defect zone at t = 0 [rad]; it turns with the
    /// shaft.
    pub inner_race_defect_position: f64,
    /// Width W_d of the roller defect [m]; 0 = no defect (Eqs. 19–24).
    pub roller_defect_width: f64,
    /// Which roller carries the defect, 1-based.
    pub roller_defect_roller: usize,
    /// Where the track irregularity TI comes from (docs/model.md §7).
    pub track_source: TrackSource,
    /// Seed of the random phases of a generated track.
    pub track_seed: u64,
    /// Shortest wavelength of a generated track [m].
    pub track_wavelength_min: f64,
    /// Longest wavelength of a generated track [m].
    pub track_wavelength_max: f64,
    /// Length of a generated track [m]; beyond it the track repeats (periodic).
    pub track_length: f64,
    /// How the wheel–rail force is obtained.
    pub wheel_rail_mode: WheelRailMode,
    /// −3 dB bandwidth of the accelerometer on the housing [Hz] (sensor.rs).
    pub sensor_bandwidth: f64,
    /// −3 dB cut-off of the 4th-order Butterworth anti-alias filter after it [Hz] (sensor.rs).
    pub sensor_anti_alias_cutoff: f64,
}

/// How the roller contacts are damped (FMI enumeration `ContactDampingModel`; the discriminants
/// are the FMI item values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ContactDampingModel {
    /// The paper's constant `contactDamping` c_rr [N·s/m] (Eq. 4).
    Constant = 1,
    /// c = 2 ζ √(k_lin(δ) m_eff) with ζ = `contactDampingRatio` (contact.rs).
    DampingRatio = 2,
}

impl ContactDampingModel {
    /// The enumeration item for an FMI integer value.
    pub fn from_index(value: i64) -> Option<ContactDampingModel> {
        match value {
            1 => Some(ContactDampingModel::Constant),
            2 => Some(ContactDampingModel::DampingRatio),
            _ => None,
        }
    }
}

/// The largest substep that keeps the errors of a healthy run below about 1 %, as a fraction of
/// the stability limit. From the accuracy study of `make accuracy` (Table 1, against a 0.25 µs
/// reference: RMS error 0.06 % at 1 µs, 1.3 % at 2 µs, 29 % at 5 µs; stability limit 15.5 µs):
/// 1 % at ≈ 1.87 µs by the h⁴ law, 0.12 of the limit. Scaled with the limit, it follows the
/// contact stiffness and the masses the same way.
pub const ACCURATE_FRACTION: f64 = 0.12;

/// Range of `sensor.bandwidth` and `sensor.antiAliasCutoff` [Hz]: below 1 Hz the filters would
/// take minutes to forget their start; above 1 MHz they would set the substep, not the contacts.
pub const MIN_SENSOR_FREQUENCY: f64 = 1.0;
pub const MAX_SENSOR_FREQUENCY: f64 = 1e6;

/// Largest accepted defect width W_d as a fraction of the roller diameter: the roller radius
/// (see `check_values`).
pub const MAX_DEFECT_WIDTH_FRACTION: f64 = 0.5;

/// Widths above this fraction of the roller diameter (3.9 mm on Table 1's 26 mm roller) are
/// accepted but lie outside what the model was checked at: the paper's 3.132 mm (12 %) and the
/// tests' widths up to it.
pub const CHECKED_DEFECT_WIDTH_FRACTION: f64 = 0.15;

/// Smallest accepted substep [s]: a corrupted FMU state or a careless unit (1e-12 instead of
/// 1e-6) would otherwise make one doStep take hours.
pub const MIN_SUBSTEP: f64 = 1e-9;

/// Largest accepted contact damping ratio: RK4 stays stable for ζ ≤ 1 within the substep limit
/// of the undamped contact (|hλ| ≥ 2.62 on the whole stable arc, above the 2.0 used).
pub const MAX_CONTACT_DAMPING_RATIO: f64 = 1.0;

/// How the wheel–rail force P is obtained (FMI enumeration `WheelRailMode`; the discriminants
/// are the FMI item values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum WheelRailMode {
    /// Hertz contact of Eq. 13 with the track irregularity.
    Hertz = 1,
    /// The input `wheelRailForce.input`, from a vehicle–track model that computes the contact.
    External = 2,
}

impl WheelRailMode {
    /// The enumeration item for an FMI integer value.
    pub fn from_index(value: i64) -> Option<WheelRailMode> {
        match value {
            1 => Some(WheelRailMode::Hertz),
            2 => Some(WheelRailMode::External),
            _ => None,
        }
    }
}

impl Default for Parameters {
    fn default() -> Self {
        Parameters {
            roller_count: 17,
            roller_diameter: 0.026,
            roller_length: 0.050,
            inner_raceway_diameter: 0.164,
            outer_raceway_diameter: 0.216,
            roller_mass: 0.2,
            inner_ring_mass: 851.0,
            outer_ring_mass: 35.0,
            youngs_modulus: 2.0e11,
            poisson_ratio: 0.25,
            contact_damping: 5.0,
            contact_damping_model: ContactDampingModel::Constant,
            contact_damping_ratio: 0.15,
            support_stiffness: 2.5e9,
            support_damping: 1.776e4,
            wheel_radius: 0.43,
            substep_size: 1e-6,
            contact_stiffness_override: 0.0,
            wheel_rail_constant_override: 0.0,
            static_wheel_load_override: 0.0,
            traction_enabled: true,
            first_roller_azimuth: std::f64::consts::FRAC_PI_2,
            outer_race_defect_width: 0.0,
            outer_race_defect_position: std::f64::consts::FRAC_PI_2,
            inner_race_defect_width: 0.0,
            inner_race_defect_position: std::f64::consts::FRAC_PI_2,
            roller_defect_width: 0.0,
            roller_defect_roller: 1,
            track_source: TrackSource::None,
            track_seed: 1,
            track_wavelength_min: 1.0,
            track_wavelength_max: 80.0,
            track_length: 4096.0,
            wheel_rail_mode: WheelRailMode::Hertz,
            sensor_bandwidth: 20e3,
            sensor_anti_alias_cutoff: 10e3,
        }
    }
}

impl Inputs {
    /// Checks one input value against its accepted range ([`Input::range`]); the caller keeps
    /// the previous value on error.
    pub fn check(input: Input, value: f64) -> Result<(), ModelError> {
        match range_rule(value, input.range(), input.unit()) {
            None => Ok(()),
            Some(rule) => Err(ModelError::InvalidInput { input, value, rule }),
        }
    }

    /// Checks all inputs.
    pub fn validate(&self) -> Result<(), ModelError> {
        Input::ALL
            .iter()
            .zip(self.to_array())
            .try_for_each(|(&input, value)| Self::check(input, value))
    }
}

/// The rule a value breaks if it is not finite or lies outside `[lo, hi]` (`unit` for the
/// message), or `None`. One wording for the model's own input check and the FMI layer's check
/// against the declared `min` and `max`.
pub fn range_rule(value: f64, (lo, hi): (f64, f64), unit: &str) -> Option<String> {
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    if !value.is_finite() {
        Some("must be finite".into())
    } else if (lo..=hi).contains(&value) {
        None
    } else if lo == -hi {
        Some(format!("magnitude must be at most {hi}{unit}"))
    } else {
        Some(format!("must lie in [{lo}, {hi}]{unit}"))
    }
}

impl Parameters {
    /// What is accepted but lies outside the range the model was checked at, in words, for the
    /// log: defect widths above [`CHECKED_DEFECT_WIDTH_FRACTION`] of the roller diameter.
    pub fn outside_checked_range(&self) -> Vec<(Parameter, f64, String)> {
        let checked = CHECKED_DEFECT_WIDTH_FRACTION * self.roller_diameter;
        [
            (
                Parameter::OuterRaceDefectWidth,
                self.outer_race_defect_width,
            ),
            (
                Parameter::InnerRaceDefectWidth,
                self.inner_race_defect_width,
            ),
            (Parameter::RollerDefectWidth, self.roller_defect_width),
        ]
        .into_iter()
        .filter(|&(_, width)| width > checked)
        .map(|(parameter, width)| {
            (
                parameter,
                width,
                format!(
                    "wider than {checked} m ({:.0} % of the roller diameter), beyond the widths \
                     the model was checked at (the paper's 3.132 mm and less)",
                    100.0 * CHECKED_DEFECT_WIDTH_FRACTION
                ),
            )
        })
        .collect()
    }

    /// Checks each value on its own (finite, sign, range); the geometry as a whole is checked in
    /// [`Parameters::derive`].
    pub(super) fn check_values(&self) -> Result<(), ModelError> {
        let n = self.roller_count;
        if !(3..=MAX_ROLLERS).contains(&n) {
            return Err(invalid(
                Parameter::RollerCount,
                n as f64,
                format!("must lie in 3..={MAX_ROLLERS}"),
            ));
        }
        let positive = [
            (Parameter::RollerDiameter, self.roller_diameter),
            (Parameter::RollerLength, self.roller_length),
            (Parameter::InnerRacewayDiameter, self.inner_raceway_diameter),
            (Parameter::OuterRacewayDiameter, self.outer_raceway_diameter),
            (Parameter::RollerMass, self.roller_mass),
            (Parameter::InnerRingMass, self.inner_ring_mass),
            (Parameter::OuterRingMass, self.outer_ring_mass),
            (Parameter::YoungsModulus, self.youngs_modulus),
            (Parameter::SupportStiffness, self.support_stiffness),
            (Parameter::WheelRadius, self.wheel_radius),
            (Parameter::SubstepSize, self.substep_size),
        ];
        for (name, value) in positive {
            if !value.is_finite() || value <= 0.0 {
                return Err(invalid(name, value, "must be finite and > 0".into()));
            }
        }
        let non_negative = [
            (Parameter::ContactDamping, self.contact_damping),
            (Parameter::SupportDamping, self.support_damping),
            (
                Parameter::ContactStiffnessOverride,
                self.contact_stiffness_override,
            ),
            (
                Parameter::WheelRailConstantOverride,
                self.wheel_rail_constant_override,
            ),
            (
                Parameter::StaticWheelLoadOverride,
                self.static_wheel_load_override,
            ),
        ];
        for (name, value) in non_negative {
            if !value.is_finite() || value < 0.0 {
                return Err(invalid(name, value, "must be finite and >= 0".into()));
            }
        }
        if !self.contact_damping_ratio.is_finite()
            || !(0.0..=MAX_CONTACT_DAMPING_RATIO).contains(&self.contact_damping_ratio)
        {
            return Err(invalid(
                Parameter::ContactDampingRatio,
                self.contact_damping_ratio,
                format!(
                    "must lie in [0, {MAX_CONTACT_DAMPING_RATIO}] (a damping ratio; 1 is \
                     critical damping)"
                ),
            ));
        }
        if !self.poisson_ratio.is_finite() || !(0.0..0.5).contains(&self.poisson_ratio) {
            return Err(invalid(
                Parameter::PoissonRatio,
                self.poisson_ratio,
                "must lie in [0, 0.5)".into(),
            ));
        }
        if !self.first_roller_azimuth.is_finite() {
            return Err(invalid(
                Parameter::FirstRollerAzimuth,
                self.first_roller_azimuth,
                "must be finite".into(),
            ));
        }
        for (name, width) in [
            (
                Parameter::OuterRaceDefectWidth,
                self.outer_race_defect_width,
            ),
            (
                Parameter::InnerRaceDefectWidth,
                self.inner_race_defect_width,
            ),
            (Parameter::RollerDefectWidth, self.roller_defect_width),
        ] {
            // At most the roller radius r_b: then the roller dips H_rb = r_b (1 - sqrt(3/4)),
            // 13.4 % of its radius, into the pit (Eqs. 16, 21-22), twenty times the paper's
            // 3.132 mm pit. Wider, the chord model describes a trench of up to the roller's
            // radius, not a spall whose edges the roller rolls over (a 25.9 mm pit on the 26 mm
            // roller would be 11 mm deep).
            let max_width = MAX_DEFECT_WIDTH_FRACTION * self.roller_diameter;
            if !width.is_finite() || width < 0.0 || width > max_width {
                return Err(invalid(
                    name,
                    width,
                    format!(
                        "must be finite, >= 0 (0 = no defect) and at most the roller radius \
                         {max_width} m (smaller than the roller diameter, by more than half: \
                         wider, the roller would drop more than 13 % of its radius into the pit \
                         and the model of a spall no longer holds)"
                    ),
                ));
            }
        }
        for (name, angle) in [
            (
                Parameter::OuterRaceDefectPosition,
                self.outer_race_defect_position,
            ),
            (
                Parameter::InnerRaceDefectPosition,
                self.inner_race_defect_position,
            ),
        ] {
            if !angle.is_finite() {
                return Err(invalid(name, angle, "must be finite".into()));
            }
        }
        if !(1..=n).contains(&self.roller_defect_roller) {
            return Err(invalid(
                Parameter::RollerDefectRoller,
                self.roller_defect_roller as f64,
                format!("must lie in 1..={n} (1..=the {})", Parameter::RollerCount),
            ));
        }
        self.check_track()?;
        if self.outer_raceway_diameter <= self.inner_raceway_diameter {
            return Err(invalid(
                Parameter::OuterRacewayDiameter,
                self.outer_raceway_diameter,
                format!(
                    "must exceed the {} = {} m",
                    Parameter::InnerRacewayDiameter,
                    self.inner_raceway_diameter
                ),
            ));
        }
        for (name, value) in [
            (Parameter::SensorBandwidth, self.sensor_bandwidth),
            (
                Parameter::SensorAntiAliasCutoff,
                self.sensor_anti_alias_cutoff,
            ),
        ] {
            if !value.is_finite() || !(MIN_SENSOR_FREQUENCY..=MAX_SENSOR_FREQUENCY).contains(&value)
            {
                return Err(invalid(
                    name,
                    value,
                    format!(
                        "must lie in [{MIN_SENSOR_FREQUENCY}, {MAX_SENSOR_FREQUENCY:e}] Hz (a \
                         frequency in Hz, not rad/s or kHz)"
                    ),
                ));
            }
        }
        if !(MIN_SUBSTEP..=1e-3).contains(&self.substep_size) {
            return Err(invalid(
                Parameter::SubstepSize,
                self.substep_size,
                format!(
                    "must lie in [{MIN_SUBSTEP:e}, 1e-3] s (below 1 ns a millisecond takes a \
                     million substeps and the round-off of t = n h dominates)"
                ),
            ));
        }
        Ok(())
    }
}

impl Parameters {
    /// The track parameters: checked always (a bad value is a mistake even when unused).
    fn check_track(&self) -> Result<(), ModelError> {
        let (min, max, length) = (
            self.track_wavelength_min,
            self.track_wavelength_max,
            self.track_length,
        );
        if !min.is_finite() || min < 0.01 {
            return Err(invalid(
                Parameter::TrackWavelengthMin,
                min,
                "must be finite and >= 0.01 m".into(),
            ));
        }
        if !max.is_finite() || max <= min {
            return Err(invalid(
                Parameter::TrackWavelengthMax,
                max,
                format!(
                    "must be finite and > the {} = {min} m",
                    Parameter::TrackWavelengthMin
                ),
            ));
        }
        if !length.is_finite() || length < max {
            return Err(invalid(
                Parameter::TrackLength,
                length,
                format!(
                    "must be finite and >= the {} = {max} m",
                    Parameter::TrackWavelengthMax
                ),
            ));
        }
        let spec = TrackSpec {
            roughness: 1.0,
            seed: 0,
            wavelength_min: min,
            wavelength_max: max,
            length,
        };
        if spec.sample_count() > MAX_TRACK_SAMPLES {
            return Err(invalid(
                Parameter::TrackLength,
                length,
                format!(
                    "needs {} samples (16 per shortest wavelength); at most \
                     {MAX_TRACK_SAMPLES} are allowed: shorten the track or raise the {}",
                    spec.sample_count(),
                    Parameter::TrackWavelengthMin
                ),
            ));
        }
        if spec.band().is_empty() {
            return Err(invalid(
                Parameter::TrackWavelengthMax,
                max,
                format!("no spectral line of a {length} m track lies in [{min}, {max}] m"),
            ));
        }
        Ok(())
    }

    /// The generated track profile, if any (deterministic in the parameters).
    pub fn track_profile(&self, derived: &Derived) -> Option<TrackProfile> {
        derived.track.as_ref().map(TrackProfile::generate)
    }
}

pub(super) fn invalid(parameter: Parameter, value: f64, rule: String) -> ModelError {
    ModelError::InvalidParameter {
        parameter,
        value,
        rule,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refusals_name_the_parameter() {
        let cases: Vec<(Parameters, Parameter)> = vec![
            (
                Parameters {
                    roller_count: 2,
                    ..Default::default()
                },
                Parameter::RollerCount,
            ),
            (
                Parameters {
                    roller_count: 30,
                    ..Default::default()
                },
                Parameter::RollerCount,
            ),
            (
                Parameters {
                    roller_mass: -1.0,
                    ..Default::default()
                },
                Parameter::RollerMass,
            ),
            (
                Parameters {
                    youngs_modulus: f64::NAN,
                    ..Default::default()
                },
                Parameter::YoungsModulus,
            ),
            (
                Parameters {
                    outer_raceway_diameter: 0.220,
                    ..Default::default()
                },
                Parameter::OuterRacewayDiameter,
            ),
            (
                Parameters {
                    outer_raceway_diameter: 0.2159,
                    ..Default::default()
                },
                Parameter::OuterRacewayDiameter,
            ),
            (
                Parameters {
                    substep_size: 1e-4,
                    ..Default::default()
                },
                Parameter::SubstepSize,
            ),
            (
                Parameters {
                    outer_race_defect_width: 0.026,
                    ..Default::default()
                },
                Parameter::OuterRaceDefectWidth,
            ),
            (
                Parameters {
                    inner_race_defect_width: -1e-3,
                    ..Default::default()
                },
                Parameter::InnerRaceDefectWidth,
            ),
            (
                Parameters {
                    roller_defect_width: f64::INFINITY,
                    ..Default::default()
                },
                Parameter::RollerDefectWidth,
            ),
            (
                Parameters {
                    roller_defect_roller: 18,
                    ..Default::default()
                },
                Parameter::RollerDefectRoller,
            ),
            (
                Parameters {
                    roller_defect_roller: 0,
                    ..Default::default()
                },
                Parameter::RollerDefectRoller,
            ),
            (
                Parameters {
                    outer_race_defect_position: f64::NAN,
                    ..Default::default()
                },
                Parameter::OuterRaceDefectPosition,
            ),
            (
                Parameters {
                    poisson_ratio: 0.5,
                    ..Default::default()
                },
                Parameter::PoissonRatio,
            ),
        ];
        for (parameters, expected) in cases {
            match parameters.derive(21_250.0) {
                Err(ModelError::InvalidParameter { parameter, .. }) => {
                    assert_eq!(parameter, expected)
                }
                other => panic!("{expected:?}: expected a refusal, got {other:?}"),
            }
        }
    }
}
