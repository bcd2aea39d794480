//! The quantities derived from the parameters (Derived: radii, clearance, K_c by Palmgren, G by
//! Zhai, P0, the defects' shapes, the RK4 stability limit), each from one source: the override
//! when it is non-zero, else the formula.
//!
//! One unit system inside: SI, radians. Empirical formulas that are stated in mm and N in the
//! literature (Palmgren, Zhai) convert at this edge, each with a test at a literature point.

use serde::{Deserialize, Serialize};

use super::creep::LongitudinalCreep;
use super::declared::Parameter;
use super::declared::{ContactDampingModel, Parameters, TrackStructure};
use super::defects::{DefectShape, Race, race_defect, roller_defect};
use super::elementary::{self, pow};
use super::error::ModelError;
use super::flexible_track::{FlexibleTrack, TrackSupport};
use super::parameters::{ACCURATE_FRACTION, GRAVITY, invalid};
use super::sensor::SensorChain;
use super::track::TrackSpec;
use super::wheel::WheelOutOfRoundness;

/// Palmgren's line-contact law δ[mm] = 3.84e-5 Q[N]^0.9 / l[mm]^0.8 (Harris, Rolling Bearing
/// Analysis), valid for steel with E = 2.075e11 Pa and ν = 0.3.
const PALMGREN_COEFFICIENT: f64 = 3.84e-5;
/// E' = E/(1 − ν²) of the steel Palmgren's law was fitted to [Pa].
const PALMGREN_REFERENCE_MODULUS: f64 = 2.075e11 / (1.0 - 0.3 * 0.3);

/// Zhai's conical-tread wheel–rail contact constant G = 4.57 R^(−0.149) · 1e-8 [m/N^(2/3)],
/// R the wheel rolling radius [m] (Zhai, Vehicle–Track Coupled Dynamics).
const ZHAI_CONICAL_COEFFICIENT: f64 = 4.57e-8;
const ZHAI_CONICAL_EXPONENT: f64 = -0.149;

/// Quantities derived from the parameters (and, for P0, the car-body load at initialization).
/// Each has one source: the override when it is non-zero, else the formula.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Derived {
    /// Roller radius r_b [m].
    pub roller_radius: f64,
    /// Inner raceway radius R_i [m].
    pub inner_radius: f64,
    /// Outer raceway radius R_o [m].
    pub outer_radius: f64,
    /// Pitch radius r_m = (R_i + R_o)/2 [m].
    pub pitch_radius: f64,
    /// Radial clearance P_d = d_ro − d_ri − 2 d_b [m]; negative is a preload.
    pub radial_clearance: f64,
    /// Hertz line-contact stiffness K_c of Q = K_c δ^(10/9) [N/m^(10/9)] (Eq. 2).
    pub contact_stiffness: f64,
    /// Wheel–rail contact constant G [m/N^(2/3)] (Eq. 11).
    pub wheel_rail_constant: f64,
    /// Static wheel load P0 [N] (Eq. 12).
    pub static_wheel_load: f64,
    /// Roller polar moment of inertia I_b = m_b r_b²/2 [kg·m²].
    pub roller_inertia: f64,
    /// Largest stable RK4 substep for the contact stiffness at these loads [s].
    pub stable_substep: f64,
    /// Largest substep whose error stays below about 1 % ([`ACCURATE_FRACTION`] of the
    /// stability limit) [s].
    pub accurate_substep: f64,
    /// Outer-race defect: depth H (Eq. 16 with the race curvature, defects.rs) and extent φ_d = W_d/R_o (Eq. 17); zero if none.
    pub outer_race_defect: DefectShape,
    /// Inner-race defect: depth H (Eq. 16 with the race curvature, defects.rs) and extent φ_d = W_d/R_i (Eq. 17); zero if none.
    pub inner_race_defect: DefectShape,
    /// Roller defect against the outer race: H (Eq. 21), φ_d = W_d/r_b (Eq. 23); zero if none.
    pub roller_defect_outer: DefectShape,
    /// Roller defect against the inner race: H (Eq. 22), φ_d = W_d/r_b; zero if none.
    pub roller_defect_inner: DefectShape,
    /// The generated track, if the track source is a spectrum.
    pub track: Option<TrackSpec>,
    /// Standard deviation of the generated track, sqrt(Σ S_v ΔΩ) [m]; 0 if none.
    pub track_standard_deviation: f64,
    /// The wheelset's longitudinal creep law (creep.rs), built whether or not it is switched on.
    pub longitudinal_creep: LongitudinalCreep,
    /// Kalker's f11 at the static wheel load P0 [N].
    pub creep_coefficient: f64,
    /// The wheel's flat and polygon (wheel.rs), if it has any.
    pub wheel: Option<WheelOutOfRoundness>,
    /// The flexible track under the wheel (flexible_track.rs), if `track.structure` is flexible.
    pub flexible_track: Option<FlexibleTrack>,
}

/// Palmgren's line-contact stiffness K_c [N/m^(10/9)] for a roller of length `length` [m],
/// scaled by E'/E'_ref with E' = E/(1 − ν²) (docs/model.md §3).
///
/// Palmgren: δ[mm] = 3.84e-5 Q^0.9 / l[mm]^0.8 ⇔ Q = (3.84e-5)^(−10/9) l[mm]^(8/9) δ[mm]^(10/9);
/// δ[mm] = 1e3 δ[m] converts to SI.
pub fn palmgren_contact_stiffness(length: f64, youngs_modulus: f64, poisson_ratio: f64) -> f64 {
    let length_mm = length * 1e3;
    let per_mm = pow(PALMGREN_COEFFICIENT, -10.0 / 9.0) * pow(length_mm, 8.0 / 9.0);
    let si = per_mm * pow(1e3, 10.0 / 9.0);
    let reduced_modulus = youngs_modulus / (1.0 - poisson_ratio * poisson_ratio);
    si * reduced_modulus / PALMGREN_REFERENCE_MODULUS
}

/// Zhai's conical-tread wheel–rail constant G [m/N^(2/3)] for wheel radius R [m] (docs/model.md §4).
pub fn zhai_wheel_rail_constant(wheel_radius: f64) -> f64 {
    ZHAI_CONICAL_COEFFICIENT * pow(wheel_radius, ZHAI_CONICAL_EXPONENT)
}

/// Small-signal stiffness dQ/dδ = (10/9) K_c^(9/10) Q^(1/10) of the Hertz line contact at load Q.
pub fn contact_tangent_stiffness(contact_stiffness: f64, load: f64) -> f64 {
    10.0 / 9.0 * pow(contact_stiffness, 0.9) * pow(load.max(1.0), 0.1)
}

/// |ω h| below which classical RK4 is stable for an undamped oscillator is 2.785; we keep a
/// margin for the nonlinear stiffening of the contacts.
const RK4_STABLE_OMEGA_H: f64 = 2.0;

impl Parameters {
    /// Validates every parameter and computes the derived quantities. `car_body_load` is the
    /// load at initialization, used only for the static wheel load P0 and the stability check.
    pub fn derive(&self, car_body_load: f64) -> Result<Derived, ModelError> {
        self.check_values()?;
        let roller_radius = self.roller_diameter / 2.0;
        let inner_radius = self.inner_raceway_diameter / 2.0;
        let outer_radius = self.outer_raceway_diameter / 2.0;
        let pitch_radius = (inner_radius + outer_radius) / 2.0;
        // Rounded to 1 pm: the difference of diameters given in metres leaves ~1e-17 m of
        // round-off (Table 1 would report a preload of 7e-18 m instead of exactly 0).
        let radial_clearance = ((self.outer_raceway_diameter
            - self.inner_raceway_diameter
            - 2.0 * self.roller_diameter)
            * 1e12)
            .round()
            / 1e12;
        let n = self.roller_count as f64;

        // Rollers must fit on the pitch circle: neighbour centre distance > d_b.
        let chord = 2.0 * pitch_radius * elementary::sin(std::f64::consts::PI / n);
        if chord <= self.roller_diameter {
            return Err(invalid(
                Parameter::RollerCount,
                n,
                format!(
                    "{} rollers of diameter {} m do not fit on the pitch circle of diameter {} m \
                     (neighbour distance {chord:.6} m must exceed the roller diameter)",
                    self.roller_count,
                    self.roller_diameter,
                    2.0 * pitch_radius
                ),
            ));
        }
        let max_clearance = 0.01 * self.roller_diameter;
        if radial_clearance > max_clearance {
            return Err(invalid(
                Parameter::OuterRacewayDiameter,
                self.outer_raceway_diameter,
                format!(
                    "radial clearance d_ro - d_ri - 2 d_b = {radial_clearance:.3e} m exceeds \
                     1 % of the roller diameter ({max_clearance:.3e} m): rollers would rattle freely"
                ),
            ));
        }
        let max_preload = 0.002 * self.roller_diameter;
        if -radial_clearance > max_preload {
            return Err(invalid(
                Parameter::OuterRacewayDiameter,
                self.outer_raceway_diameter,
                format!(
                    "preload -(d_ro - d_ri - 2 d_b) = {:.3e} m exceeds 0.2 % of the roller \
                     diameter ({max_preload:.3e} m): beyond the Hertz line-contact law",
                    -radial_clearance
                ),
            ));
        }

        let contact_stiffness = if self.contact_stiffness_override > 0.0 {
            self.contact_stiffness_override
        } else {
            palmgren_contact_stiffness(self.roller_length, self.youngs_modulus, self.poisson_ratio)
        };
        let wheel_rail_constant = if self.wheel_rail_constant_override > 0.0 {
            self.wheel_rail_constant_override
        } else {
            zhai_wheel_rail_constant(self.wheel_radius)
        };
        let total_mass = self.outer_ring_mass + self.inner_ring_mass + n * self.roller_mass;
        let static_wheel_load = if self.static_wheel_load_override > 0.0 {
            self.static_wheel_load_override
        } else {
            car_body_load + total_mass * GRAVITY
        };

        // Stability of RK4 for a roller between two contacts at a generous peak load
        // (10 × the mean load per roller, preload included).
        let preload_load = contact_stiffness * pow((-radial_clearance / 2.0).max(0.0), 10.0 / 9.0);
        let peak_load = 10.0 * static_wheel_load / n + preload_load;
        let k = contact_tangent_stiffness(contact_stiffness, peak_load);
        let omega_roller = (2.0 * k / self.roller_mass).sqrt();
        let omega_support = (self.support_stiffness / self.outer_ring_mass).sqrt();
        // Damping: for a damping ratio ζ ≤ 1 RK4 is stable for |hλ| up to at least 2.62, so the
        // undamped limit holds; an overdamped constant c_rr (ζ > 1, two contacts on a roller)
        // has its fastest eigenvalue at ω (ζ + √(ζ² − 1)).
        let zeta = match self.contact_damping_model {
            ContactDampingModel::Constant => {
                // c_rr on each of two contacts: ζ = 2 c_rr / (2 √(2 k m_b)).
                self.contact_damping / (2.0 * k * self.roller_mass).sqrt()
            }
            ContactDampingModel::DampingRatio => self.contact_damping_ratio,
        };
        let overdamping = if zeta > 1.0 {
            zeta + (zeta * zeta - 1.0).sqrt()
        } else {
            1.0
        };
        let mechanical_limit = RK4_STABLE_OMEGA_H / (omega_roller * overdamping).max(omega_support);
        // The sensor's sections (ζ ≤ 1) are stable for |hλ| ≤ 2.0 at their fastest pole.
        let sensor_limit = RK4_STABLE_OMEGA_H
            / SensorChain::new(self.sensor_bandwidth, self.sensor_anti_alias_cutoff).fastest_pole();
        let stable_substep = mechanical_limit.min(sensor_limit);
        if self.substep_size > stable_substep {
            let what = if sensor_limit < mechanical_limit {
                format!(
                    "the sensor filters (sensor.bandwidth {} Hz, sensor.antiAliasCutoff {} Hz)",
                    self.sensor_bandwidth, self.sensor_anti_alias_cutoff
                )
            } else {
                "the contact stiffness at these loads".to_string()
            };
            return Err(invalid(
                Parameter::SubstepSize,
                self.substep_size,
                format!("must not exceed the RK4 stability limit {stable_substep:.3e} s of {what}"),
            ));
        }

        let none = DefectShape {
            depth: 0.0,
            extent: 0.0,
        };
        let race = |width: f64, radius: f64, race: Race| {
            if width > 0.0 {
                race_defect(roller_radius, radius, width, race)
            } else {
                none
            }
        };
        let (roller_defect_outer, roller_defect_inner) = if self.roller_defect_width > 0.0 {
            roller_defect(
                roller_radius,
                inner_radius,
                outer_radius,
                self.roller_defect_width,
            )
        } else {
            (none, none)
        };

        let track = self.track_source.roughness().map(|roughness| TrackSpec {
            roughness,
            seed: u64::from(self.track_seed),
            wavelength_min: self.track_wavelength_min,
            wavelength_max: self.track_wavelength_max,
            length: self.track_length,
        });

        let longitudinal_creep = LongitudinalCreep::new(
            self.youngs_modulus,
            self.poisson_ratio,
            self.wheel_radius,
            self.wheel_rail_rail_head_radius,
        );
        Ok(Derived {
            track_standard_deviation: track.map_or(0.0, |t| t.variance().sqrt()),
            track,
            outer_race_defect: race(self.outer_race_defect_width, outer_radius, Race::Outer),
            inner_race_defect: race(self.inner_race_defect_width, inner_radius, Race::Inner),
            roller_defect_outer,
            roller_defect_inner,
            roller_radius,
            inner_radius,
            outer_radius,
            pitch_radius,
            radial_clearance,
            contact_stiffness,
            wheel_rail_constant,
            static_wheel_load,
            roller_inertia: 0.5 * self.roller_mass * roller_radius * roller_radius,
            longitudinal_creep,
            creep_coefficient: longitudinal_creep.f11(static_wheel_load),
            wheel: WheelOutOfRoundness::new(
                self.wheel_radius,
                (
                    self.wheel_flat_length,
                    self.wheel_flat_shape,
                    self.wheel_flat_angular_position,
                ),
                (
                    self.wheel_polygon_order,
                    self.wheel_polygon_amplitude,
                    self.wheel_polygon_phase,
                ),
            ),
            flexible_track: (self.track_structure == TrackStructure::Flexible).then(|| {
                FlexibleTrack::new(&TrackSupport {
                    rail_mass_per_length: self.track_rail_mass_per_length,
                    rail_bending_stiffness: self.track_rail_bending_stiffness,
                    sleeper_spacing: self.track_sleeper_spacing,
                    pad: (self.track_pad_stiffness, self.track_pad_damping),
                    sleeper_mass: self.track_sleeper_mass,
                    foundation: (
                        self.track_foundation_stiffness,
                        self.track_foundation_damping,
                    ),
                })
            }),
            stable_substep,
            // The accuracy study measured the bearing's error; the sensor is accurate wherever
            // it is stable (its poles sit far below the contacts').
            accurate_substep: (ACCURATE_FRACTION * mechanical_limit).min(stable_substep),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/model.md §3: K_c = 8.06e4 l[mm]^(8/9) N/mm^(10/9), 5.6e9 N/m^(10/9) for l = 50 mm at the
    /// reference steel, ≈ 5.3e9 for E = 2.0e11, ν = 0.25.
    #[test]
    fn palmgren_stiffness_at_literature_point() {
        let reference = palmgren_contact_stiffness(0.05, 2.075e11, 0.3);
        assert!((reference / 5.62e9 - 1.0).abs() < 0.005, "{reference}");
        // Per mm: 8.06e4 · 50^(8/9) N/mm^(10/9) at δ = 1 mm.
        let per_mm = reference / 1e3_f64.powf(10.0 / 9.0);
        assert!((per_mm / (8.06e4 * 50f64.powf(8.0 / 9.0)) - 1.0).abs() < 0.002);
        let table1 = palmgren_contact_stiffness(0.05, 2.0e11, 0.25);
        assert!((table1 / 5.26e9 - 1.0).abs() < 0.005, "{table1}");
    }

    /// docs/model.md §4: G ≈ 5.18e-8 m/N^(2/3) for R = 0.43 m; P0 ≈ 29 975 N for Table 1.
    #[test]
    fn wheel_rail_constants_at_literature_point() {
        let derived = Parameters::default().derive(21_250.0).unwrap();
        assert!((derived.wheel_rail_constant / 5.18e-8 - 1.0).abs() < 0.002);
        assert!((derived.static_wheel_load - 29_975.0).abs() < 1.0);
        assert_eq!(derived.radial_clearance, 0.0);
    }
}
