//! The time derivative of the Jacobian along a twist, `J'`, and the joint accelerations
//! `q'' = J x'' + J' x'`: the closed forms against finite differences along paths through the
//! workspace, the central-difference default of the trait against the closed forms, linearity in
//! the twist, and the errors.

mod common;

use common::{direction, workspace_pose};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;
use stiction_kinematics::{
    Jacobian, JointLimits, Joints, KinematicsError, ParallelMechanism, StewartGough, StewartParams,
    ThreePrps, ThreePrpsParams, Twist, apply_twist,
};

fn prps() -> ThreePrps<f64> {
    ThreePrps::new(ThreePrpsParams::default()).unwrap()
}

fn stewart() -> StewartGough<f64> {
    StewartGough::new(StewartParams::default()).unwrap()
}

/// A mechanism that implements only what the trait requires, so that it runs the trait's
/// central-difference default of `jacobian_with_rate`.
struct DefaultRate<M>(M);

impl<M: ParallelMechanism<f64>> ParallelMechanism<f64> for DefaultRate<M> {
    fn home(&self) -> Isometry3<f64> {
        self.0.home()
    }
    fn joint_limits(&self) -> &JointLimits<f64> {
        self.0.joint_limits()
    }
    fn length_scale(&self) -> f64 {
        self.0.length_scale()
    }
    fn inverse_geometric(
        &self,
        pose: &Isometry3<f64>,
    ) -> Result<Joints<f64>, KinematicsError<f64>> {
        self.0.inverse_geometric(pose)
    }
    fn inverse_with_jacobian(
        &self,
        pose: &Isometry3<f64>,
    ) -> Result<(Joints<f64>, Jacobian<f64>), KinematicsError<f64>> {
        self.0.inverse_with_jacobian(pose)
    }
}

/// The size of a twist as the trait's default measures it (m/s): the largest component,
/// rotations times the length scale.
fn size<M: ParallelMechanism<f64>>(m: &M, twist: &Twist<f64>) -> f64 {
    (0..6).map(|i| twist[i].abs() * if i < 3 { 1.0 } else { m.length_scale() }).fold(0.0, f64::max)
}

/// `dJ/dt` along the path `apply_twist(pose, t twist)` (on which the twist is constant) by the
/// fourth-order central difference `(8 (J(h) - J(-h)) - (J(2h) - J(-2h))) / (12 h)`, with `h`
/// chosen so that the plate moves `delta = 1e-5` m (rotations weighed by the length scale).
///
/// Truncation: `h^4 |J^(5)| / 30`; the entries vary on the length of the 3-PRPS arm,
/// `l = 0.02` m (the Stewart legs on 0.1 m), so relative to `J'` it is about
/// `(delta / l)^4 / 30 ~ 2e-15`. Rounding: the Jacobian's entries, O(1), carry about 5e-16 of
/// rounding (a few ulps, plus the pose's own rounding of ~1e-17 m times the 50 /m curvature);
/// the difference divides that by `12 h / 18` (the weights sum to 18), so about
/// `8e-16 size / delta ~ 1e-10 size`.
fn finite_difference<M: ParallelMechanism<f64>>(
    m: &M,
    pose: &Isometry3<f64>,
    twist: &Twist<f64>,
) -> Jacobian<f64> {
    let h = 1e-5 / size(m, twist);
    let at = |steps: f64| m.jacobian(&apply_twist(pose, &(twist * (steps * h)))).unwrap();
    ((at(1.0) - at(-1.0)) * 8.0 - (at(2.0) - at(-2.0))) / (12.0 * h)
}

/// Tolerance on `J'` against the finite difference, per m/s of twist size: ten times the
/// rounding estimate above (the truncation is negligible). Observed: at most 9.9e-11.
const FD_TOLERANCE: f64 = 1e-9;

/// A workspace pose and a twist from proptest's unit arrays; the twist spans the workspace box
/// of `common::direction` per second (m/s, rad/s).
fn pose_and_twist<M: ParallelMechanism<f64>>(
    m: &M,
    unit: [f64; 6],
    fraction: f64,
    rate: [f64; 6],
) -> Option<(Isometry3<f64>, Twist<f64>)> {
    let pose = workspace_pose(m, &direction(m, unit), fraction)?;
    let twist = direction(m, rate);
    (size(m, &twist) > 1e-6).then_some((pose, twist))
}

fn check_against_finite_differences<M: ParallelMechanism<f64>>(
    m: &M,
    (unit, fraction, rate): ([f64; 6], f64, [f64; 6]),
) -> Result<(), TestCaseError> {
    let Some((pose, twist)) = pose_and_twist(m, unit, fraction, rate) else { return Ok(()) };
    let (jacobian, analytic) = m.jacobian_with_rate(&pose, &twist).unwrap();
    prop_assert_eq!(jacobian, m.jacobian(&pose).unwrap());
    let numeric = finite_difference(m, &pose, &twist);
    let error = (analytic - numeric).amax();
    prop_assert!(
        error <= FD_TOLERANCE * size(m, &twist),
        "error {error:e} analytic {analytic} numeric {numeric}"
    );
    Ok(())
}

/// The trait's default against the closed form. The default's displacement is
/// `delta = cbrt(eps) L` (3.0e-7 m for the 3-PRPS, 3.6e-7 m for the Stewart platform), so its
/// truncation error is `delta^2 / 6` times the third derivative of `J` along the unit twist.
/// The steepest entries are the 3-PRPS carriages' `tan psi = f(r) = r / sqrt(l^2 - r^2)`, with
/// third derivative `3 l^2 (l^2 + 4 r^2) / c^7 <= 6 / l^3` in the workspace (`|r| <= 6` mm,
/// `c >= 0.019` m), and `r` moving at most `2 sqrt(3)` m per m of unit twist (`v` and
/// `omega x lever` each up to `sqrt(3)` in max-norm units): `delta^2 / 6 * 6 / l^3 * 42 ~
/// 5e-7` per m/s of twist size. Rounding adds `5e-16 / delta ~ 2e-9`. Tolerance 6e-7 size;
/// observed at most 1.4e-8 size (the bound takes every worst case at once), against entries of
/// `J'` up to ~60 size: the default must agree with the closed form to 1e-8 relative.
fn check_default_against_closed_form<M: ParallelMechanism<f64>>(
    m: M,
    (unit, fraction, rate): ([f64; 6], f64, [f64; 6]),
) -> Result<(), TestCaseError> {
    let Some((pose, twist)) = pose_and_twist(&m, unit, fraction, rate) else { return Ok(()) };
    let closed = m.jacobian_with_rate(&pose, &twist).unwrap();
    let m = DefaultRate(m);
    let Ok(default) = m.jacobian_with_rate(&pose, &twist) else {
        // The default needs the displaced poses; it fails only on the boundary.
        prop_assert!(fraction > 0.99);
        return Ok(());
    };
    prop_assert_eq!(default.0, closed.0);
    let error = (default.1 - closed.1).amax();
    prop_assert!(error <= 6e-7 * size(&m, &twist), "error {error:e}");
    Ok(())
}

/// `J'` is linear in the twist: `J'(a x + b y) = a J'(x) + b J'(y)`. Entries up to ~60 /m times
/// twist sizes up to 0.012 m/s times `|a|, |b| <= 2`, so up to ~3, each side a dozen roundings
/// of 1e-16 relative: 1e-14 absolute (observed: 2.2e-16).
fn check_linearity<M: ParallelMechanism<f64>>(
    m: &M,
    (unit, fraction, rate): ([f64; 6], f64, [f64; 6]),
    other: [f64; 6],
    (a, b): (f64, f64),
) -> Result<(), TestCaseError> {
    let Some((pose, x)) = pose_and_twist(m, unit, fraction, rate) else { return Ok(()) };
    let y = direction(m, other);
    let rate_of = |twist: &Twist<f64>| m.jacobian_with_rate(&pose, twist).unwrap().1;
    let error = (rate_of(&(x * a + y * b)) - (rate_of(&x) * a + rate_of(&y) * b)).amax();
    prop_assert!(error <= 1e-14, "error {error:e}");
    prop_assert_eq!(rate_of(&Twist::zeros()), Jacobian::zeros());
    Ok(())
}

/// A smooth path with a varying twist: `p(t) = p_0 + A sin(t + phase)` per axis and
/// `R(t) = exp(theta(t) k) R_0` about a fixed unit axis `k`, `theta(t) = B sin(t + phase_r)`
/// (so `omega = theta' k` and `omega' = theta'' k`). Returns the pose, twist and twist rate
/// at `t`.
struct Path {
    start: Isometry3<f64>,
    amplitude: Vector3<f64>,
    phase: Vector3<f64>,
    axis: Vector3<f64>,
    angle: f64,
    angle_phase: f64,
}

impl Path {
    fn at(&self, t: f64) -> (Isometry3<f64>, Twist<f64>, Twist<f64>) {
        let wave = |k: usize, order: i32| {
            let x = t + self.phase[k];
            self.amplitude[k] * [x.sin(), x.cos(), -x.sin()][order as usize]
        };
        let y = t + self.angle_phase;
        let [theta, rate, acceleration] = [y.sin(), y.cos(), -y.sin()].map(|f| self.angle * f);
        let p = self.start.translation.vector + Vector3::from_fn(|k, _| wave(k, 0));
        let rotation = UnitQuaternion::from_scaled_axis(self.axis * theta) * self.start.rotation;
        let pose = Isometry3::from_parts(Translation3::from(p), rotation);
        let v = Vector3::from_fn(|k, _| wave(k, 1));
        let dv = Vector3::from_fn(|k, _| wave(k, 2));
        let twist = Twist::from_fn(|i, _| if i < 3 { v[i] } else { self.axis[i - 3] * rate });
        let accel =
            Twist::from_fn(|i, _| if i < 3 { dv[i] } else { self.axis[i - 3] * acceleration });
        (pose, twist, accel)
    }
}

/// `q''` against the second central difference of the inverse kinematics along the path, at
/// `t = 0`, with `h = 1e-3` s. The path moves at most a stroke's fraction per second (rates of
/// 1 rad/s), so `q'''' ` is of the order of the joint excursions (<= 1e-2 m/s^4, the
/// kinematics' curvature adding `A^2 / l` terms of the same order): truncation
/// `h^2 |q''''| / 12 ~ 1e-9` m/s^2. Rounding: joints (and the poses they come from) good to
/// ~1e-17 m, times `4 / h^2`: 4e-11 m/s^2. Tolerance 1e-8 m/s^2 (observed: at most 2.7e-10)
/// against accelerations of ~1e-3 m/s^2.
fn check_joint_acceleration<M: ParallelMechanism<f64>>(
    m: &M,
    (unit, fraction): ([f64; 6], f64),
    (amplitude, phase): ([f64; 3], [f64; 3]),
    (axis, angle, angle_phase): ([f64; 3], f64, f64),
) -> Result<(), TestCaseError> {
    let Some(start) = workspace_pose(m, &direction(m, unit), fraction) else { return Ok(()) };
    let axis = Vector3::from(axis);
    if axis.norm() < 0.1 {
        return Ok(());
    }
    let stroke = m.joint_limits().upper().max();
    let path = Path {
        start,
        amplitude: Vector3::from(amplitude) * (0.2 * stroke),
        phase: Vector3::from(phase),
        axis: axis.normalize(),
        angle: angle * 0.2 * stroke / m.length_scale(),
        angle_phase,
    };
    let h = 1e-3;
    let joints = |t: f64| m.inverse_geometric(&path.at(t).0);
    let (Ok(ahead), Ok(now), Ok(behind)) = (joints(h), joints(0.0), joints(-h)) else {
        return Ok(()); // the path left the reach near the boundary
    };
    let numeric = (ahead - now * 2.0 + behind) / (h * h);
    let (pose, twist, acceleration) = path.at(0.0);
    let analytic = m.joint_acceleration(&pose, &twist, &acceleration).unwrap();
    let error = (analytic - numeric).amax();
    prop_assert!(error <= 1e-8, "error {error:e} analytic {analytic} numeric {numeric}");
    Ok(())
}

fn unit6() -> impl Strategy<Value = [f64; 6]> {
    prop::array::uniform6(-1.0f64..=1.0)
}

fn case() -> impl Strategy<Value = ([f64; 6], f64, [f64; 6])> {
    (unit6(), 0.0f64..=1.0, unit6())
}

/// A path's translation `(amplitude, phase)` and rotation `(axis, angle, phase)` parameters.
type PathParams = (([f64; 3], [f64; 3]), ([f64; 3], f64, f64));

fn path() -> impl Strategy<Value = PathParams> {
    let unit3 = prop::array::uniform3(-1.0f64..=1.0);
    let phase3 = prop::array::uniform3(0.0f64..6.3);
    ((unit3.clone(), phase3), (unit3, -1.0f64..=1.0, 0.0f64..6.3))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn prps_rate_matches_finite_differences(c in case()) {
        check_against_finite_differences(&prps(), c)?;
    }

    #[test]
    fn stewart_rate_matches_finite_differences(c in case()) {
        check_against_finite_differences(&stewart(), c)?;
    }

    #[test]
    fn default_rate_matches_the_closed_forms(c in case()) {
        check_default_against_closed_form(prps(), c)?;
        check_default_against_closed_form(stewart(), c)?;
    }

    #[test]
    fn rate_is_linear_in_the_twist(
        c in case(), other in unit6(), a in -2.0f64..2.0, b in -2.0f64..2.0,
    ) {
        check_linearity(&prps(), c, other, (a, b))?;
        check_linearity(&stewart(), c, other, (a, b))?;
    }

    #[test]
    fn joint_acceleration_matches_the_path(
        unit in unit6(), fraction in 0.0f64..=0.8, (translation, rotation) in path(),
    ) {
        check_joint_acceleration(&prps(), (unit, fraction), translation, rotation)?;
        check_joint_acceleration(&stewart(), (unit, fraction), translation, rotation)?;
    }
}

/// At home, moving along x, only the carriages' directions turn (the vertical rows' `[z; lever
/// x z]` change only with the lever, which a translation does not turn): the closed form's
/// structure, checked independently of any finite difference. Carriage `i` turns at
/// `e_i (e_i . v) l^2 / l^3` (at home `c_i = l`), so `J'[(i, 0)] = e_ix^2 / l` for x speed 1.
#[test]
fn prps_rate_at_home_along_x() {
    let m = prps();
    let twist = Twist::from([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let (_, rate) = m.jacobian_with_rate(&m.home(), &twist).unwrap();
    let l = m.params().arm_length;
    for i in 0..3 {
        let angle = m.params().first_leg_angle + (120.0 * i as f64).to_radians();
        let e = Vector3::new(angle.cos(), angle.sin(), 0.0);
        // Row i: [n'; lever x n'] with n' = e e_x / l and lever = r_p e, so the moment is 0.
        for c in 0..3 {
            approx::assert_abs_diff_eq!(rate[(i, c)], e[c] * e.x / l, epsilon = 1e-12);
            approx::assert_abs_diff_eq!(rate[(i, 3 + c)], 0.0, epsilon = 1e-15);
        }
        for c in 0..6 {
            assert_eq!(rate[(3 + i, c)], 0.0);
        }
    }
}

/// The default scales a tiny twist up to its displacement before dividing: a subnormal twist
/// gives a (subnormal) rate, not an overflowing step. The closed form's entry is
/// `e_x^2 / l * 5e-324` (see above), at most 50 times the smallest subnormal.
#[test]
fn default_rate_of_a_subnormal_twist_is_tiny() {
    let twist = Twist::from([5e-324, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let m = DefaultRate(prps());
    let (_, rate) = m.jacobian_with_rate(&m.home(), &twist).unwrap();
    assert!(rate.amax() <= 1e-321, "{rate}");
}

#[test]
fn rate_rejects_bad_input() {
    let nan = Twist::from([0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0]);
    let inf = Twist::from([0.0, 0.0, 0.0, 0.0, f64::INFINITY, 0.0]);
    // Out of the 3-PRPS's reach: 1 m off home.
    let far = Isometry3::translation(1.0, 0.0, 0.04);
    for m in [&prps() as &dyn ParallelMechanism<f64>, &DefaultRate(prps())] {
        assert!(matches!(
            m.jacobian_with_rate(&far, &Twist::repeat(1.0)),
            Err(KinematicsError::Unreachable { .. })
        ));
    }
    for m in [&prps() as &dyn ParallelMechanism<f64>, &stewart(), &DefaultRate(prps())] {
        let home = m.home();
        for bad in [nan, inf] {
            assert_eq!(m.jacobian_with_rate(&home, &bad), Err(KinematicsError::NonFinite));
            assert_eq!(
                m.joint_acceleration(&home, &Twist::zeros(), &bad),
                Err(KinematicsError::NonFinite)
            );
            assert_eq!(
                m.joint_acceleration(&home, &bad, &Twist::zeros()),
                Err(KinematicsError::NonFinite)
            );
        }
    }
}

/// The f32 closed form against the f64 one at the same pose and twist. The carriage rows' rate
/// divides by `c^3` (`c = l cos psi >= 0.019` m in the workspace); in f32 the cancellation in
/// `e . d` leaves ~4e-9 m of `c`, a relative 2e-7, tripled by the cube, plus a few roundings of
/// 6e-8 each: about 1e-6 relative on entries up to ~60 /m times the twist size. 1e-4 per m/s of
/// twist size leaves a margin near 2 over that; observed: at most 2.4e-5.
#[test]
fn f32_rate_matches_f64() {
    let m32 = ThreePrps::<f32>::new(ThreePrpsParams::default()).unwrap();
    let s32 = StewartGough::<f32>::new(StewartParams::default()).unwrap();
    let mut checked = 0;
    for k in 0..64 {
        let unit = |j: usize| ((k * 7 + j * 3) as f64 * 0.71).sin();
        let (a, b) = ([0, 1, 2, 3, 4, 5].map(unit), [6, 7, 8, 9, 10, 11].map(unit));
        let Some(pose) = workspace_pose(&m32, &direction(&m32, a), 0.7) else { continue };
        let twist: Twist<f32> = direction(&m32, b);
        let r32 = m32.jacobian_with_rate(&pose, &twist).unwrap().1.cast::<f64>();
        let r64 = prps().jacobian_with_rate(&pose.cast(), &twist.cast()).unwrap().1;
        let scale = size(&prps(), &twist.cast());
        assert!((r32 - r64).amax() <= 1e-4 * scale, "{r32} vs {r64}");
        let Some(pose) = workspace_pose(&s32, &direction(&s32, a), 0.7) else { continue };
        let twist: Twist<f32> = direction(&s32, b);
        let r32 = s32.jacobian_with_rate(&pose, &twist).unwrap().1.cast::<f64>();
        let r64 = stewart().jacobian_with_rate(&pose.cast(), &twist.cast()).unwrap().1;
        assert!((r32 - r64).amax() <= 1e-4 * size(&stewart(), &twist.cast()));
        checked += 1;
    }
    assert!(checked > 50);
}
