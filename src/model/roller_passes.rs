//! The per-roller passes of the right-hand side besides the race contacts: the roller centres
//! and velocities ([`roller_centres`]), the roller–roller contact of a neighbouring pair
//! ([`roller_pair`]) and the roller equations of motion ([`roller_equations`]).

use super::constants::Constants;
use super::race_contacts::RollerRows;

/// Roller–roller contact between centres (x_j, z_j) and (x_k, z_k) with velocities (Eqs. 2, 4,
/// docs/model.md §9): the force on roller k along the line of centres (its negative acts on j) and
/// the power the contact's damping dissipates [N, N, W]. Rollers farther apart than a diameter
/// are told apart by the squared distance, without a square root (the comparison has a margin
/// of 1e-12, so a touching pair is never missed).
#[inline(always)]
pub(super) fn roller_pair(
    c: &Constants,
    (xj, zj): (f64, f64),
    (xk, zk): (f64, f64),
    (vxj, vzj): (f64, f64),
    (vxk, vzk): (f64, f64),
) -> (f64, f64, f64) {
    let (dx, dz) = (xk - xj, zk - zj);
    let squared = dx * dx + dz * dz;
    if squared >= c.pair_contact_limit {
        return (0.0, 0.0, 0.0);
    }
    let dist = squared.sqrt();
    let inverse = 1.0 / dist;
    let (nx, nz) = (dx * inverse, dz * inverse);
    let rate = -(nx * (vxk - vxj) + nz * (vzk - vzj));
    let (load, dissipated) =
        c.contact
            .damped_normal_force(c.roller_diameter - dist, rate, c.contact_mass);
    (load * nx, load * nz, dissipated)
}

/// Pass 2 of [`derivatives`](super::derivatives::derivatives): centres p = r e_r and
/// velocities ṙ e_r + r θ̇ e_θ relative to the outer ring, and 1/r. Each slice written is its
/// own argument, so the compiler knows they do not overlap and the loop vectorizes without
/// run-time checks (as in the other per-roller passes); the rows read come as one array.
///
/// Returns whether any two neighbouring rollers (cyclic) are closer than √`pair_limit` (their
/// diameter, with a margin), from the centres as the loop forms them: roller j is compared
/// with roller j − 1 of the previous iteration (a recurrence the vectorizer turns into a lane
/// shift), not by reading the centres back. Read back, roller j + 1's centre would straddle
/// two stores just made, which the processor cannot forward: the loads would wait for the
/// stores to reach the cache.
#[inline(always)]
pub(super) fn roller_centres(
    [radius, radial_rate, orbital_rate, sin, cos]: [&[f64]; 5],
    pair_limit: f64,
    px: &mut [f64],
    pz: &mut [f64],
    vx: &mut [f64],
    vz: &mut [f64],
    inverse_radius: &mut [f64],
) -> bool {
    let n = radius.len();
    let (radial_rate, orbital_rate, sin, cos) =
        (&radial_rate[..n], &orbital_rate[..n], &sin[..n], &cos[..n]);
    let (px, pz, vx, vz, inverse_radius) = (
        &mut px[..n],
        &mut pz[..n],
        &mut vx[..n],
        &mut vz[..n],
        &mut inverse_radius[..n],
    );
    // The first roller has no predecessor in the loop: an infinitely distant one.
    let (mut previous_x, mut previous_z) = (f64::INFINITY, f64::INFINITY);
    let mut touching = false;
    for j in 0..n {
        let (r, rdot, thdot, s, co) = (radius[j], radial_rate[j], orbital_rate[j], sin[j], cos[j]);
        let (x, z) = (r * co, r * s);
        px[j] = x;
        pz[j] = z;
        vx[j] = rdot * co - r * thdot * s;
        vz[j] = rdot * s + r * thdot * co;
        inverse_radius[j] = 1.0 / r;
        let (dx, dz) = (x - previous_x, z - previous_z);
        touching |= dx * dx + dz * dz < pair_limit;
        (previous_x, previous_z) = (x, z);
    }
    // The pair that closes the ring: roller N − 1 and roller 0.
    let (dx, dz) = (px[0] - previous_x, pz[0] - previous_z);
    touching | (dx * dx + dz * dz < pair_limit)
}

/// What the roller equations read: the rollers' kinematics, the frame's acceleration with
/// gravity, 1/m_b and 1/I_b, and the force and spin moment on each roller.
pub(super) struct RollerLoads<'a> {
    pub rollers: &'a RollerRows<'a>,
    /// (gy, gz) = g ẑ + q̈_o: gravity and the frame's acceleration act together [m/s²].
    pub carried: [f64; 2],
    pub inverse_mass: f64,
    pub inverse_inertia: f64,
    /// Force on roller j [N] and its spin moment [N·m].
    pub fy: &'a [f64],
    pub fz: &'a [f64],
    pub moment: &'a [f64],
}

/// The roller equations of motion in the outer ring's translating frame (Eqs. 28–29,
/// docs/model.md §8) into the time derivatives of the six roller states. Everything read comes
/// in one struct (`loads`); each row written is its own argument, so that the compiler knows
/// they are disjoint (in a struct or an array they would not be, and the loop would not
/// vectorize).
#[inline(always)]
pub(super) fn roller_equations(
    loads: &RollerLoads,
    d_radius: &mut [f64],
    d_radial_rate: &mut [f64],
    d_azimuth: &mut [f64],
    d_orbital_rate: &mut [f64],
    d_spin: &mut [f64],
    d_spin_rate: &mut [f64],
) {
    let RollerLoads {
        rollers,
        carried: [gy, gz],
        inverse_mass,
        inverse_inertia,
        fy,
        fz,
        moment,
    } = *loads;
    let RollerRows {
        radius,
        radial_rate,
        orbital_rate,
        spin_rate,
        sin,
        cos,
        inverse_radius,
        ..
    } = *rollers;
    let n = radius.len();
    let (radial_rate, orbital_rate, spin_rate) =
        (&radial_rate[..n], &orbital_rate[..n], &spin_rate[..n]);
    let (sin, cos, inverse_radius) = (&sin[..n], &cos[..n], &inverse_radius[..n]);
    let (fy, fz, moment) = (&fy[..n], &fz[..n], &moment[..n]);
    let (d_radius, d_radial_rate, d_azimuth) = (
        &mut d_radius[..n],
        &mut d_radial_rate[..n],
        &mut d_azimuth[..n],
    );
    let (d_orbital_rate, d_spin, d_spin_rate) = (
        &mut d_orbital_rate[..n],
        &mut d_spin[..n],
        &mut d_spin_rate[..n],
    );
    for j in 0..n {
        let (r, rdot, thdot, s, co) = (radius[j], radial_rate[j], orbital_rate[j], sin[j], cos[j]);
        let f_r = fy[j] * co + fz[j] * s;
        let f_t = -fy[j] * s + fz[j] * co;
        let g_r = gy * co + gz * s;
        let g_t = -gy * s + gz * co;
        d_radius[j] = rdot;
        d_radial_rate[j] = r * thdot * thdot + f_r * inverse_mass - g_r;
        d_azimuth[j] = thdot;
        d_orbital_rate[j] = (f_t * inverse_mass - g_t - 2.0 * rdot * thdot) * inverse_radius[j];
        d_spin[j] = spin_rate[j];
        d_spin_rate[j] = moment[j] * inverse_inertia;
    }
}
