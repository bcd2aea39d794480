//! The checks of every parameter and input, naming it: each parameter against the bounds the
//! model description declares for it ([`Parameter::bounds`], generated), then the rules that
//! tie parameters to each other, written here. The parameters themselves ([`Parameters`], with
//! Table 1 of the paper as start values) are declared in the XML (declared.rs).
//!
//! One unit system inside: SI, radians. Empirical formulas that are stated in mm and N in the
//! literature (Palmgren, Zhai) convert at this edge, each with a test at a literature point.

use super::declared::{Parameter, Parameters, TrackStructure, WheelRailMode};
use super::derived::Derived;
use super::error::ModelError;
use super::inputs::{Input, Inputs};
use super::track::{
    MAX_TRACK_SAMPLES, MeasuredTrack, TrackProfile, TrackSource, TrackSpec, TrackTable,
};

/// The largest roller count the interface supports (`roller[k].*` outputs exist for k = 1..=40).
pub const MAX_ROLLERS: usize = 40;

/// Gravitational acceleration g [m/s²]. 9.81 reproduces docs/model.md §4's P0 ≈ 29 975 N.
pub const GRAVITY: f64 = 9.81;

/// The largest substep that keeps the errors of a healthy run below about 1 %, as a fraction of
/// the stability limit. From the accuracy study of `make accuracy` (docs/performance.md): the
/// error grows as h⁴ and reaches 1 % at 0.12 of the stability limit on Table 1. Scaled with the
/// limit, it follows the contact stiffness and the masses the same way.
pub const ACCURATE_FRACTION: f64 = 0.12;

/// Largest accepted defect width W_d as a fraction of the roller diameter: the roller radius
/// (see `check_values`).
pub const MAX_DEFECT_WIDTH_FRACTION: f64 = 0.5;

/// Widths above this fraction of the roller diameter (3.9 mm on Table 1's 26 mm roller) are
/// accepted but lie outside what the model was checked at: the paper's 3.132 mm (12 %) and the
/// tests' widths up to it.
pub const CHECKED_DEFECT_WIDTH_FRACTION: f64 = 0.15;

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

    /// Checks each value against its declared bounds, in the XML's order, then the rules that
    /// tie parameters to each other; the geometry as a whole is checked in
    /// [`Parameters::derive`].
    pub(super) fn check_values(&self) -> Result<(), ModelError> {
        for parameter in Parameter::ALL {
            let Some(value) = self.number(parameter) else {
                continue;
            };
            if let Some(rule) = parameter.bounds().rule(value) {
                return Err(invalid(parameter, value, rule));
            }
        }
        if self.roller_count > MAX_ROLLERS {
            // The declared max is MAX_ROLLERS (a test ties them); this guards the arrays.
            return Err(invalid(
                Parameter::RollerCount,
                self.roller_count as f64,
                format!("must be at most {MAX_ROLLERS}"),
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
            if width > max_width {
                return Err(invalid(
                    name,
                    width,
                    format!(
                        "must be at most the roller radius {max_width} m (smaller than the \
                         roller diameter, by more than half: wider, the roller would drop more \
                         than 13 % of its radius into the pit and the model of a spall no longer \
                         holds)"
                    ),
                ));
            }
        }
        let n = self.roller_count;
        if self.roller_defect_roller > n {
            return Err(invalid(
                Parameter::RollerDefectRoller,
                self.roller_defect_roller as f64,
                format!("must lie in 1..={n} (1..={})", Parameter::RollerCount),
            ));
        }
        if self.wheel_flat_length > self.wheel_radius {
            return Err(invalid(
                Parameter::WheelFlatLength,
                self.wheel_flat_length,
                format!(
                    "must be at most {} = {} m (a flat as long as the wheel's radius is a \
                     sixth of its circumference)",
                    Parameter::WheelRadius,
                    self.wheel_radius
                ),
            ));
        }
        let out_of_round = self.wheel_flat_length > 0.0
            || (self.wheel_polygon_order > 0 && self.wheel_polygon_amplitude > 0.0);
        if out_of_round && self.wheel_rail_mode == WheelRailMode::External {
            // The wheel's shape acts through the Hertz contact of Eq. 13, which an external
            // wheel–rail force replaces: the flat or polygon would silently do nothing.
            let (parameter, value) = if self.wheel_flat_length > 0.0 {
                (Parameter::WheelFlatLength, self.wheel_flat_length)
            } else {
                (
                    Parameter::WheelPolygonAmplitude,
                    self.wheel_polygon_amplitude,
                )
            };
            return Err(invalid(
                parameter,
                value,
                format!(
                    "has no effect with {} = external: the wheel's shape acts through the \
                     model's own Hertz contact, which the input wheelRailForce.input replaces \
                     (model the flat or polygon in the vehicle-track model that computes the \
                     force, or use {} = hertz)",
                    Parameter::WheelRailMode,
                    Parameter::WheelRailMode
                ),
            ));
        }
        if self.track_structure == TrackStructure::Flexible
            && self.wheel_rail_mode == WheelRailMode::External
        {
            // The flexible track carries the wheel through the Hertz contact of Eq. 13, which an
            // external wheel–rail force replaces: the track would silently do nothing.
            return Err(invalid(
                Parameter::TrackStructure,
                TrackStructure::Flexible as i32 as f64,
                format!(
                    "(flexible) has no effect with {} = external: the track carries the wheel \
                     through the model's own Hertz contact, which the input \
                     wheelRailForce.input replaces (model the track in the vehicle-track model \
                     that computes the force, or use {} = hertz)",
                    Parameter::WheelRailMode,
                    Parameter::WheelRailMode
                ),
            ));
        }
        self.check_track()?;
        if self.outer_raceway_diameter <= self.inner_raceway_diameter {
            return Err(invalid(
                Parameter::OuterRacewayDiameter,
                self.outer_raceway_diameter,
                format!(
                    "must exceed {} = {} m",
                    Parameter::InnerRacewayDiameter,
                    self.inner_raceway_diameter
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
        if max <= min {
            return Err(invalid(
                Parameter::TrackWavelengthMax,
                max,
                format!("must be > {} = {min} m", Parameter::TrackWavelengthMin),
            ));
        }
        if length < max {
            return Err(invalid(
                Parameter::TrackLength,
                length,
                format!("must be >= {} = {max} m", Parameter::TrackWavelengthMax),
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
                     {MAX_TRACK_SAMPLES} are allowed: shorten the track or raise {}",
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
        if self.track_source == TrackSource::File && self.track_file.trim().is_empty() {
            return Err(ModelError::InvalidFile {
                parameter: Parameter::TrackFile,
                name: self.track_file.clone(),
                line: None,
                reason: format!(
                    "names no file: {} = file needs the name of a file of (distance, \
                     irregularity)",
                    Parameter::TrackSource
                ),
            });
        }
        Ok(())
    }

    /// The profile the wheel reads: the generated one, or the file's (read now: a bad file is
    /// refused here, with its name, line and reason); `None` for no track or an external one.
    /// The file is read each time a model is built (also when an FMU state is restored: the
    /// state holds the file's name, not its points).
    pub fn track_table(&self, derived: &Derived) -> Result<Option<TrackTable>, ModelError> {
        if self.track_source == TrackSource::File {
            let track =
                MeasuredTrack::read(&self.track_file).map_err(|error| ModelError::InvalidFile {
                    parameter: Parameter::TrackFile,
                    name: self.track_file.clone(),
                    line: error.line,
                    reason: error.reason,
                })?;
            return Ok(Some(TrackTable::Measured(track)));
        }
        Ok(self.track_profile(derived).map(TrackTable::Generated))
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
                    outer_race_defect_angular_position: f64::NAN,
                    ..Default::default()
                },
                Parameter::OuterRaceDefectAngularPosition,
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
