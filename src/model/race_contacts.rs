//! The race contacts of all rollers (pass 4 of the right-hand side): the geometry of both
//! contacts of every roller, the contact laws of all 2N contacts in chunks of [`LANES`], the
//! forces and moments on the rollers and the ring sums in a fixed order.

use super::constants::Constants;
use super::contact::ContactDamping;
use super::defect_rows::{DefectRow, DefectRows, DefectSide};
use super::parameters::MAX_ROLLERS;

/// Width of the chunks in which the race-contact pass evaluates the contact laws: eight
/// doubles, one AVX-512 register, two AVX2 and four SSE2 registers. The chunk is a
/// fixed-length loop that the compiler turns into vector instructions of whatever width the
/// instruction set has; every lane does the same operations in the same order, so the result
/// does not depend on the width (`crate::dispatch_unsafe`).
pub(super) const LANES: usize = 8;
/// Room for the race contacts of all rollers (inner and outer), padded to whole chunks.
const CONTACTS: usize = 2 * MAX_ROLLERS + LANES;
const _: () = assert!(
    MAX_ROLLERS.is_multiple_of(LANES),
    "the per-roller arrays hold whole chunks"
);
const _: () = assert!(
    CONTACTS / LANES <= u32::BITS as usize,
    "race_contact_laws keeps one bit per chunk in a u32"
);

/// The race contacts of one evaluation (pass 4 of
/// [`derivatives`](super::derivatives::derivatives)), per contact: the outer contact of roller j at
/// index j, the inner one at N + j, so that the 2N contacts fill whole chunks but the last. Outer
/// first: every outer contact carries load (the rollers' weight and centrifugal force press them
/// outwards), while the inner contacts outside the load zone do not, and the last chunk, which
/// holds inner contacts only (N + 15, N + 16 for 17 rollers), is then skipped whenever those lack
/// contact (with the outer contacts last, the last chunk would hold loaded outer contacts and never
/// be skipped).
#[derive(Debug, Clone)]
pub(super) struct ContactRows {
    /// (δ, δ̇, v_s) in, (N, F_t, dissipated power) out.
    input: [[f64; CONTACTS]; 3],
    pub output: [[f64; CONTACTS]; 3],
    /// (n_y, n_z, 1/d) of the inner contact of roller j: the unit normal (from the inner-ring
    /// centre to the roller's) and the inverse distance of the centres.
    inner_normal: [[f64; MAX_ROLLERS]; 3],
    /// Per roller j, for the ring sums: its forces on the inner and the outer ring, its torque
    /// on the inner ring and the power its two contacts dissipate. Zero past N (never
    /// written), so that the sums can run over whole chunks.
    ring_terms: [[f64; MAX_ROLLERS]; 6],
}

impl ContactRows {
    pub fn new() -> Self {
        let z = [0.0; MAX_ROLLERS];
        ContactRows {
            input: [[0.0; CONTACTS]; 3],
            output: [[0.0; CONTACTS]; 3],
            inner_normal: [z; 3],
            ring_terms: [z; 6],
        }
    }
}

/// Σ_j row[j] over whole chunks in a fixed order, the same on every instruction set: lane l
/// sums rows l, l + 8, l + 16, …; then the eight lane sums pairwise. The rows past N are zero.
#[inline(always)]
fn chunked_sum(row: &[f64; MAX_ROLLERS], n: usize) -> f64 {
    let mut lanes = [0.0; LANES];
    for k in 0..n.div_ceil(LANES) {
        let chunk = chunk(row, k * LANES);
        for l in 0..LANES {
            lanes[l] += chunk[l];
        }
    }
    let [a, b, c, d, e, f, g, h] = lanes;
    ((a + b) + (c + d)) + ((e + f) + (g + h))
}

/// Normal load, traction force (along the contact tangent, on the roller) and dissipated power
/// (damping and traction slip) of damped race contacts with deflections `deflection`, rates
/// `rate` and slips `slip` (Eqs. 2, 4–6) [N, N, W], one contact per index. The damping law and
/// whether there is traction are compile-time choices (`RATIO`, `TRACTION`), taken once per
/// evaluation outside the loop; the body has no branch, and the loop's length is known only at
/// run time, so the compiler's loop vectorizer turns it into vector code of the instruction
/// set's full width. (A loop of a constant eight lanes is unrolled first and then left to the
/// straight-line vectorizer, which packed it for AVX2 and not for AVX-512.) Every index does
/// the same operations in the same order, so the width does not change a bit.
#[inline(always)]
fn race_contact_run<const RATIO: bool, const TRACTION: bool>(
    c: &Constants,
    [deflection, rate, slip]: [&[f64]; 3],
    [load, traction, power]: [&mut [f64]; 3],
) {
    let n = deflection.len();
    let (rate, slip) = (&rate[..n], &slip[..n]);
    let (load, traction, power) = (&mut load[..n], &mut traction[..n], &mut power[..n]);
    for l in 0..n {
        let (normal, damping_power) =
            c.contact
                .damped_normal_force_of::<RATIO>(deflection[l], rate[l], c.contact_mass);
        let ft = if TRACTION {
            c.contact.traction_coefficient(slip[l]) * normal
        } else {
            0.0
        };
        load[l] = normal;
        traction[l] = ft;
        // The traction acts along the slip: its power κ N v_s ≥ 0 is lost.
        power[l] = damping_power + ft * slip[l];
    }
}

/// The contact laws of the first `count` contacts of `input` into `output`, in chunks of
/// [`LANES`] (the lanes past `count` are computed from whatever they hold, and ignored). A chunk
/// of contacts that all lack contact (the inner contacts outside the load zone) has no load,
/// traction or power: the laws give exactly these zeros for δ ≤ 0, so it is zero-filled; each
/// maximal run of consecutive chunks with contact is evaluated by one [`race_contact_run`].
#[inline(always)]
fn race_contact_laws<const RATIO: bool, const TRACTION: bool>(
    c: &Constants,
    count: usize,
    input: &[[f64; CONTACTS]; 3],
    output: &mut [[f64; CONTACTS]; 3],
) {
    let [d, r, s] = input;
    let [load, traction, power] = output;
    // Bit k: chunk k has a contact (branch-free over its lanes).
    let mut touching = 0u32;
    for k in 0..count.div_ceil(LANES) {
        let mut any = false;
        for &dl in chunk(d, k * LANES) {
            any |= dl > 0.0;
        }
        touching |= u32::from(any) << k;
    }
    let mut k = 0;
    while k < count.div_ceil(LANES) {
        if touching & (1 << k) == 0 {
            for row in [&mut *load, &mut *traction, &mut *power] {
                *chunk_mut(row, k * LANES) = [0.0; LANES];
            }
            k += 1;
            continue;
        }
        // The run of touching chunks from k: as many as there are one bits from bit k on.
        let end = k + (!(touching >> k)).trailing_zeros() as usize;
        let run = k * LANES..end * LANES;
        race_contact_run::<RATIO, TRACTION>(
            c,
            [&d[run.clone()], &r[run.clone()], &s[run.clone()]],
            [
                &mut load[run.clone()],
                &mut traction[run.clone()],
                &mut power[run],
            ],
        );
        k = end;
    }
}

/// The [`LANES`] values of `row` from `at`.
#[inline(always)]
fn chunk(row: &[f64], at: usize) -> &[f64; LANES] {
    row[at..at + LANES]
        .try_into()
        .expect("a chunk has LANES values")
}

#[inline(always)]
fn chunk_mut(row: &mut [f64], at: usize) -> &mut [f64; LANES] {
    (&mut row[at..at + LANES])
        .try_into()
        .expect("a chunk has LANES values")
}

/// Position and velocity (y, z, ẏ, ż) of the inner-ring centre relative to the outer-ring
/// centre, and the inner race surface speed.
pub(super) struct RingKinematics {
    pub inner: [f64; 4],
    pub inner_surface_speed: f64,
}

/// Forces of all rollers on the rings, summed lane by lane in a fixed order, the torque about +X on the
/// inner ring [N, N·m], and the power the race contacts dissipate [W].
pub(super) struct RingLoads {
    pub inner: [f64; 2],
    pub outer: [f64; 2],
    pub inner_torque: f64,
    pub dissipated: f64,
}

/// What step 1 of [`race_contacts`] reads: the rings' kinematics, the radii (r_b, R_i, R_o),
/// the rollers' rows and the defect rows of the inner and the outer contacts.
struct GeometryInputs<'a, R> {
    rings: &'a RingKinematics,
    radii: (f64, f64, f64),
    rollers: &'a RollerRows<'a>,
    defects: [DefectSide<R>; 2],
}

/// Step 1 of [`race_contacts`] for rollers 0..N (Eqs. 1, 3): the geometry of both contacts of
/// every roller, in one loop. The inner contact from the distance of the centres,
/// δ_i = R_i + r_b − |p − c_r| − δ_d, δ̇_i = −n·(ṗ − ċ_r) − dδ_d/dt,
/// v_s = t·(ċ_r − ṗ) + ω_i R_i + ω_b r_b with t = (−n_z, n_y), and its normal and inverse
/// distance for the forces; the outer one in the frame's own polar coordinates (the outer-ring
/// centre is the frame's origin, so n = e_r and ṗ·e_r = ṙ, ṗ·e_θ = r θ̇ exactly),
/// δ_o = r + r_b − R_o − δ_d, δ̇_o = ṙ − dδ_d/dt, v_s = −r θ̇ − ω_b r_b.
///
/// The rows it reads come in one [`GeometryInputs`]. Of the rows it writes, the inner and the
/// outer contacts' (δ, δ̇, v_s) lie N apart in the same rows of [`ContactRows`], which the
/// compiler proves disjoint only when each is an argument of its own (a `&mut` slice); the
/// inner contacts' (n_y, n_z, 1/d) are rows of one array, a constant distance apart. That makes
/// eight arguments, the project's limit (clippy.toml).
#[inline(always)]
fn contact_geometry<R: DefectRow>(
    inputs: &GeometryInputs<R>,
    deflection: &mut [f64],
    rate: &mut [f64],
    slip: &mut [f64],
    outer_deflection: &mut [f64],
    outer_rate_out: &mut [f64],
    outer_slip: &mut [f64],
    normal: &mut [[f64; MAX_ROLLERS]; 3],
) {
    let GeometryInputs {
        rings,
        radii: (rb, ri, ro),
        rollers,
        defects: [inner_defect, outer_defect],
    } = *inputs;
    let n = rollers.px.len();
    let (px, pz) = (&rollers.px[..n], &rollers.pz[..n]);
    let (vx, vz) = (&rollers.vx[..n], &rollers.vz[..n]);
    let spin_rate = &rollers.spin_rate[..n];
    let (radius, radial_rate) = (&rollers.radius[..n], &rollers.radial_rate[..n]);
    let orbital_rate = &rollers.orbital_rate[..n];
    let [nx_out, nz_out, inverse_out] = normal;
    let (nx_out, nz_out) = (&mut nx_out[..n], &mut nz_out[..n]);
    let inverse_out = &mut inverse_out[..n];
    let [yr, zr, vyr, vzr] = rings.inner;
    for j in 0..n {
        let (dx, dz) = (px[j] - yr, pz[j] - zr);
        let squared = dx * dx + dz * dz;
        // 1/dist as √q · (1/q): the root and the division run side by side, not one after the
        // other (within 1.5 ulp of 1/dist, for the normal; δ uses the root itself).
        let (dist, inverse_squared) = (squared.sqrt(), 1.0 / squared);
        let inverse = dist * inverse_squared;
        let (nx, nz) = (dx * inverse, dz * inverse);
        let (rvx, rvz) = (vyr - vx[j], vzr - vz[j]);
        // x − 0 is x: without defects (`NoDefects`, zero) no rows of zeros are read.
        deflection[j] = ri + rb - dist - inner_defect.reduction.at(j);
        rate[j] = nx * rvx + nz * rvz - inner_defect.rate.at(j);
        slip[j] = -nz * rvx + nx * rvz + rings.inner_surface_speed + spin_rate[j] * rb;
        nx_out[j] = nx;
        nz_out[j] = nz;
        if R::PRESENT {
            // Read only by the defects' slope terms.
            inverse_out[j] = inverse;
        }
        outer_deflection[j] = radius[j] + rb - ro - outer_defect.reduction.at(j);
        outer_rate_out[j] = radial_rate[j] - outer_defect.rate.at(j);
        outer_slip[j] = -(radius[j] * orbital_rate[j]) - spin_rate[j] * rb;
    }
}

/// The rows [`contact_forces`] reads, for rollers 0..N: the contact laws' results of the
/// inner and the outer contacts, the inner contacts' normals and inverse distances, the
/// rollers' e_r and 1/r, and the defects' slopes (none for a healthy bearing). Rows that are
/// only read can share a struct; the rows written are each their own argument (or rows of one
/// array, a constant distance apart), so that the compiler knows they are disjoint.
struct ForceRows<'a, R> {
    load: &'a [f64],
    ft: &'a [f64],
    power: &'a [f64],
    outer_load: &'a [f64],
    outer_ft: &'a [f64],
    outer_power: &'a [f64],
    nx: &'a [f64],
    nz: &'a [f64],
    inverse: &'a [f64],
    sin: &'a [f64],
    cos: &'a [f64],
    inverse_radius: &'a [f64],
    inner_defect: DefectSide<R>,
    outer_defect: DefectSide<R>,
}

/// Step 3 of [`race_contacts`] for rollers 0..N: the rows it reads in one [`ForceRows`]; the rows
/// it writes each their own argument, or rows of one array (`ring_terms`, whose rows lie a
/// constant distance apart), so that the compiler knows they are disjoint. Without the defects'
/// slope rows their terms are left out, not added as zeros (which could turn a −0 into +0).
#[inline(always)]
fn contact_forces<R: DefectRow>(
    (rb, ri): (f64, f64),
    rows: &ForceRows<R>,
    fy: &mut [f64],
    fz: &mut [f64],
    moment: &mut [f64],
    ring_terms: &mut [[f64; MAX_ROLLERS]; 6],
) {
    let ForceRows {
        load,
        ft,
        power,
        outer_load,
        outer_ft,
        outer_power,
        nx,
        nz,
        inverse,
        sin,
        cos,
        inverse_radius,
        inner_defect,
        outer_defect,
    } = *rows;
    let n = load.len();
    let (fy, fz, moment) = (&mut fy[..n], &mut fz[..n], &mut moment[..n]);
    let [
        inner_fy,
        inner_fz,
        outer_fy,
        outer_fz,
        inner_torque,
        dissipated,
    ] = ring_terms;
    let (inner_fy, inner_fz) = (&mut inner_fy[..n], &mut inner_fz[..n]);
    let (outer_fy, outer_fz) = (&mut outer_fy[..n], &mut outer_fz[..n]);
    let (inner_torque, dissipated) = (&mut inner_torque[..n], &mut dissipated[..n]);
    for j in 0..n {
        // Inner contact: N along +n on the roller, the traction and the tangential force of
        // a defect's slope (energy-consistent defects) along t = (−n_z, n_y).
        let (load_i, ft_i) = (load[j], ft[j]);
        let tangential = if R::PRESENT {
            ft_i + load_i * inner_defect.slope_azimuth.at(j) * inverse[j]
        } else {
            ft_i
        };
        let fy_i = load_i * nx[j] - tangential * nz[j];
        let fz_i = load_i * nz[j] + tangential * nx[j];
        // Outer contact: N along −e_r, the tangential force along e_θ.
        let (load_o, ft_o) = (outer_load[j], outer_ft[j]);
        let tangential = if R::PRESENT {
            ft_o + load_o * outer_defect.slope_azimuth.at(j) * inverse_radius[j]
        } else {
            ft_o
        };
        let fy_o = -load_o * cos[j] - tangential * sin[j];
        let fz_o = -load_o * sin[j] + tangential * cos[j];
        fy[j] = fy_i + fy_o;
        fz[j] = fz_i + fz_o;
        let traction = -(rb * ft_i) + rb * ft_o;
        moment[j] = if R::PRESENT {
            traction
                + load_i * inner_defect.slope_spin.at(j)
                + load_o * outer_defect.slope_spin.at(j)
        } else {
            traction
        };
        // The rings get the opposite forces.
        inner_fy[j] = -fy_i;
        inner_fz[j] = -fz_i;
        outer_fy[j] = -fy_o;
        outer_fz[j] = -fz_o;
        inner_torque[j] = if R::PRESENT {
            load_i * inner_defect.slope_ring.at(j) - ri * ft_i
        } else {
            -(ri * ft_i)
        };
        dissipated[j] = power[j] + outer_power[j];
    }
}

/// The rollers' kinematics that the race-contact pass and the roller equations read: polar state
/// (r, ṙ, θ̇, ω_b), e_r = (cos θ, sin θ), 1/r, and centres and velocities relative to the outer
/// ring. Rows that are only read can share a struct: the compiler needs to know only that the
/// rows a pass writes are disjoint (each its own argument) from each other and from these.
pub(super) struct RollerRows<'a> {
    pub radius: &'a [f64],
    pub radial_rate: &'a [f64],
    pub orbital_rate: &'a [f64],
    pub spin_rate: &'a [f64],
    pub sin: &'a [f64],
    pub cos: &'a [f64],
    pub inverse_radius: &'a [f64],
    pub px: &'a [f64],
    pub pz: &'a [f64],
    pub vx: &'a [f64],
    pub vz: &'a [f64],
}

/// Step 1 of [`race_contacts`] with the defect rows `defects` (inner, outer contacts): splits
/// the rows of [`ContactRows`] it writes into the arguments of [`contact_geometry`].
#[inline(always)]
fn geometry_step<R: DefectRow>(
    radii: (f64, f64, f64),
    (rings, rollers): (&RingKinematics, &RollerRows),
    defects: [DefectSide<R>; 2],
    w: &mut ContactRows,
) {
    let n = rollers.px.len();
    let inputs = GeometryInputs {
        rings,
        radii,
        rollers,
        defects,
    };
    let [deflection, rate, slip] = &mut w.input;
    let (outer_deflection, deflection) = deflection[..2 * n].split_at_mut(n);
    let (outer_rate, rate) = rate[..2 * n].split_at_mut(n);
    let (outer_slip, slip) = slip[..2 * n].split_at_mut(n);
    contact_geometry(
        &inputs,
        deflection,
        rate,
        slip,
        outer_deflection,
        outer_rate,
        outer_slip,
        &mut w.inner_normal,
    );
}

/// Step 3 of [`race_contacts`] with the defect rows `defects` (inner, outer contacts): the
/// forces and moments on the rollers into `[fy, fz, moment]`, the ring terms into `w`.
#[inline(always)]
fn forces_step<R: DefectRow>(
    radii: (f64, f64),
    rollers: &RollerRows,
    [inner_defect, outer_defect]: [DefectSide<R>; 2],
    w: &mut ContactRows,
    [fy, fz, moment]: [&mut [f64]; 3],
) {
    let n = rollers.px.len();
    let [load, ft, power] = &w.output;
    let (outer_load, load) = load[..2 * n].split_at(n);
    let (outer_ft, ft) = ft[..2 * n].split_at(n);
    let (outer_power, power) = power[..2 * n].split_at(n);
    let [nx, nz, inverse] = &w.inner_normal;
    let rows = ForceRows {
        load,
        ft,
        power,
        outer_load,
        outer_ft,
        outer_power,
        nx: &nx[..n],
        nz: &nz[..n],
        inverse: &inverse[..n],
        sin: &rollers.sin[..n],
        cos: &rollers.cos[..n],
        inverse_radius: &rollers.inverse_radius[..n],
        inner_defect,
        outer_defect,
    };
    contact_forces(radii, &rows, fy, fz, moment, &mut w.ring_terms);
}

/// The race contacts of all rollers (pass 4 of [`derivatives`](super::derivatives::derivatives)):
/// loads, the forces and moment on each roller, and the loads on the rings. Positions and
/// velocities are relative to the outer-ring centre (the roller frame of docs/model.md §8), so the
/// outer race is centred at the origin and at rest, and `rings.inner` is c_r − c_o and ċ_r − ċ_o.
///
/// In four steps, none of which branches per contact:
/// 1. geometry of both contacts of every roller ([`contact_geometry`], a loop over rollers that
///    vectorizes);
/// 2. the contact laws of all 2N contacts in chunks of [`LANES`] (δ^(10/9), damping, traction
///    and its exponential: most of the cost); an unloaded contact gives zeros. Gathering the
///    loaded ones first cost more than it saved (about 25 of the 34 contacts of Table 1's
///    bearing carry load);
/// 3. the forces and moments of every roller (vectorizes);
/// 4. the ring sums, lane by lane in a fixed order ([`chunked_sum`]).
///
/// Steps 1 and 3 are each one kernel, generic over the defect rows ([`DefectRow`]): `defects`
/// (whether the model has any) chooses the rows of [`DefectRows`] or
/// [`NoDefects`](super::defect_rows::NoDefects), so that a healthy bearing neither reads nor
/// adds rows of zeros.
#[inline(always)]
pub(super) fn race_contacts(
    c: &Constants,
    rings: &RingKinematics,
    rollers: &RollerRows,
    (defects, [inner, outer]): (bool, [&DefectRows; 2]),
    work: &mut ContactRows,
    [fy, fz, moment]: [&mut [f64]; 3],
) -> RingLoads {
    let n = rollers.px.len();
    let w = work;
    let (rb, ri, ro) = (c.roller_radius, c.inner_radius, c.outer_radius);

    // 1. Geometry.
    if defects {
        geometry_step(
            (rb, ri, ro),
            (rings, rollers),
            [inner.side(n), outer.side(n)],
            w,
        );
    } else {
        geometry_step((rb, ri, ro), (rings, rollers), [DefectSide::NONE; 2], w);
    }

    // 2. The contact laws of all 2N contacts.
    let count = 2 * n;
    match (c.contact.damping, c.traction) {
        (ContactDamping::Constant(_), true) => {
            race_contact_laws::<false, true>(c, count, &w.input, &mut w.output)
        }
        (ContactDamping::Constant(_), false) => {
            race_contact_laws::<false, false>(c, count, &w.input, &mut w.output)
        }
        (ContactDamping::Ratio(_), true) => {
            race_contact_laws::<true, true>(c, count, &w.input, &mut w.output)
        }
        (ContactDamping::Ratio(_), false) => {
            race_contact_laws::<true, false>(c, count, &w.input, &mut w.output)
        }
    }

    // 3. The forces and moments.
    if defects {
        forces_step(
            (rb, ri),
            rollers,
            [inner.side(n), outer.side(n)],
            w,
            [fy, fz, moment],
        );
    } else {
        forces_step(
            (rb, ri),
            rollers,
            [DefectSide::NONE; 2],
            w,
            [fy, fz, moment],
        );
    }

    // 4. The rings.
    let [
        inner_fy,
        inner_fz,
        outer_fy,
        outer_fz,
        inner_torque,
        dissipated,
    ] = &w.ring_terms;
    RingLoads {
        inner: [chunked_sum(inner_fy, n), chunked_sum(inner_fz, n)],
        outer: [chunked_sum(outer_fy, n), chunked_sum(outer_fz, n)],
        inner_torque: chunked_sum(inner_torque, n),
        dissipated: chunked_sum(dissipated, n),
    }
}
