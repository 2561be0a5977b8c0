//! Kinematics of six-degree-of-freedom parallel mechanisms: the 3-PRPS micro-positioning
//! manipulator of the reference paper, and the Stewart-Gough platform, behind one trait,
//! [`ParallelMechanism`].
//!
//! Each mechanism gives closed-form inverse kinematics (pose to joints) and its analytic
//! [`Jacobian`]; the trait adds forward kinematics (joints to pose) by damped Newton iteration,
//! warm-started from a previous pose, with a reported residual. Everything per call is
//! allocation-free, generic over `f32` and `f64` ([`Real`]), and reports failure through
//! [`KinematicsError`] (unreachable pose, joint beyond its stroke, singular configuration,
//! no convergence) rather than returning a wrong pose.
//!
//! # Conventions
//!
//! - SI units: m and rad.
//! - The base frame has z up. A pose is an [`Isometry3`](nalgebra::Isometry3) mapping plate-frame
//!   coordinates to base-frame coordinates: translation `p` (the plate origin) and rotation `R`.
//!   [`pose_from_xyz_rpy`] and [`ParallelMechanism::pose_from_home`] build poses from a
//!   translation and roll, pitch, yaw (`R = Rz(yaw) Ry(pitch) Rx(roll)`).
//! - Joints are a [`Joints`] vector of six actuator coordinates (m), ordered as documented per
//!   mechanism.
//! - **Jacobian**: `q' = J [v; omega]`, where `v` is the velocity of the plate origin and `omega`
//!   the angular velocity, both in base-frame coordinates (see [`Twist`]). This is the
//!   derivative of the inverse kinematics along a twist, exactly the derivative Newton needs,
//!   and it stays well-defined at every orientation (unlike a roll-pitch-yaw parametrisation).
//!   A finite twist is applied with [`apply_twist`] (`p' = p + dp`, `R' = exp([dtheta]x) R`).
//!   Near `R = I`, roll, pitch and yaw rates equal `omega`, so the columns read as
//!   `(x, y, z, roll, pitch, yaw)`.
//! - **Jacobian rate**: [`ParallelMechanism::jacobian_with_rate`] gives `J' = dJ/dt` while the
//!   plate moves with a twist (closed form for both mechanisms), and
//!   [`ParallelMechanism::joint_acceleration`] the joint accelerations
//!   `q'' = J [v'; omega'] + J' [v; omega]`: what a rigid-body model needs for its
//!   velocity-product terms.
//!
//! # The 3-PRPS manipulator (a reconstruction)
//!
//! The publications that give the manipulator's exact geometry were not available, so
//! [`ThreePrps`] is a reconstruction that matches its description: three horizontal actuators
//! set x, y and yaw, three vertical ones set z, roll and pitch; each leg is
//! prismatic-revolute-prismatic-spherical; the legs are 120 deg apart; and a circle drawn by
//! the plate makes some horizontal actuator reverse every 60 deg. Every dimension is a parameter
//! of [`ThreePrpsParams`]; the defaults below are the reconstruction's, not measured values.
//!
//! Leg `i = 0, 1, 2` sits at angle `phi_i = phi_0 + i 120 deg` (default `phi_0 = 90 deg`), with
//! radial unit vector `e_i = (cos phi_i, sin phi_i, 0)` and tangential unit vector
//! `t_i = (-sin phi_i, cos phi_i, 0)`.
//!
//! - **P**, actuated, horizontal: a carriage on a guide along `t_i` through
//!   `G_i = r_b e_i - l t_i`, at `C_i = G_i + q_i t_i`.
//! - **R**, passive: a vertical axis through `C_i` carrying a horizontal arm of length `l` in the
//!   direction `a_i = cos(psi_i) t_i + sin(psi_i) e_i`, with `|psi_i| < 90 deg` (the arm points
//!   along `+t_i`; the mirrored assembly is not modelled).
//! - **P**, actuated, vertical, at the arm's tip: stroke `w_i`.
//! - **S**, passive: centre `S_i = C_i + l a_i + (h_0 + w_i) z`, which is also the plate's joint
//!   `S_i = p + R (r_p e_i)`.
//!
//! Defaults: `r_b = r_p = 50 mm`, `l = 20 mm`, `h_0 = 40 mm`, strokes `q_i, w_i` in `+-3 mm`.
//!
//! **Joint order**: `(q0, q1, q2, w0, w1, w2)`, the horizontal carriages, then the vertical
//! strokes.
//!
//! **Inverse kinematics**, in closed form, leg by leg: `w_i = S_i.z - h_0`; with
//! `d_i = S_i.xy - G_i`, `l sin(psi_i) = e_i . d_i` and `q_i = t_i . d_i - l cos(psi_i)`. The pose
//! is reachable while `|e_i . d_i| < l` for every leg and all six joints lie within their strokes.
//! No trigonometric function is evaluated: `l cos(psi_i) = sqrt((l - e_i . d_i)(l + e_i . d_i))`.
//!
//! **Home**: `p = (0, 0, h_0)`, `R = I`; with `r_p = r_b` all joints are zero there. At home the
//! Jacobian decouples: the carriages see only `(x, y, yaw)` and the vertical strokes only
//! `(z, roll, pitch)`, because every plate joint lies in the plate's horizontal plane.
//!
//! **A circle** of radius `R_c < l` about home, `p = home + R_c (cos theta, sin theta, 0)`, gives
//! (for `r_p = r_b`) `e_i . d_i = R_c cos(theta - phi_i)` and so
//! `q_i = R_c sin(theta - phi_i) + l - sqrt(l^2 - R_c^2 cos^2(theta - phi_i))`. Its derivative
//! `R_c cos(theta - phi_i) (1 - R_c sin(theta - phi_i) / sqrt(...))` vanishes only where
//! `cos(theta - phi_i) = 0`: carriage `i` reverses exactly at `theta = phi_i +- 90 deg`, twice
//! per revolution, and the three carriages together reverse at every multiple of 60 deg.
//!
//! # The Stewart-Gough platform
//!
//! [`StewartGough`] is the 6-UPS hexapod most users own: six legs of variable length between
//! pairs of joints on a base circle and a plate circle (layout in [`StewartParams`]). Joint `k`
//! is the extension of leg `k` from its home length, and the inverse kinematics is simply the
//! leg length `|p + R P_k - B_k|`.
//!
//! # Forward kinematics
//!
//! [`ParallelMechanism::forward`] solves `IK(pose) = q` by Newton's method on the analytic
//! Jacobian, starting from a warm start such as the previous sample's pose. Each Jacobian is
//! made dimensionless, row-equilibrated and LU-factored as a 6x6 array; the factorisation is
//! reused for further (chord) steps while they still cut the residual a hundredfold, so a warm
//! start needs one factorisation per call. Steps that would leave the mechanism's reach or not
//! lower the residual are halved. The iteration stops when the joint residual
//! `|IK(pose) - q|` is at most the tolerance of [`ForwardConfig`], and fails with
//! [`KinematicsError::NotConverged`] at its iteration cap, or with [`KinematicsError::Singular`]
//! when the [conditioning](ParallelMechanism::conditioning) at a factored pose falls below the
//! configured threshold. The returned [`ForwardSolution`] carries the pose, the residual and the
//! number of steps: one to three from a warm start a few sampling periods away.
//!
//! Since the residual is the closed-form IK itself, a returned pose reproduces the joints to
//! within the tolerance by construction. Its distance from the true pose is at most about the
//! residual divided by the conditioning (rotations weighted by the length scale), which the
//! singularity threshold keeps bounded.
//!
//! # Example
//!
//! Inverse kinematics of a commanded pose, then forward kinematics of those joints from home:
//!
//! ```
//! use stiction_kinematics::{ForwardConfig, ParallelMechanism, ThreePrps, ThreePrpsParams};
//!
//! let robot = ThreePrps::<f64>::new(ThreePrpsParams::default())?;
//! // 1 mm along x, 0.5 mm up, yawed by 10 mrad.
//! let target = robot.pose_from_home(1e-3, 0.0, 0.5e-3, 0.0, 0.0, 0.01);
//! let joints = robot.inverse(&target)?;
//! // The vertical strokes carry the lift (yaw keeps the plate joints at their height).
//! assert!(joints.fixed_rows::<3>(3).iter().all(|w| (w - 0.5e-3).abs() < 1e-15));
//!
//! let solution = robot.forward(&joints, &robot.home(), &ForwardConfig::default())?;
//! assert!(solution.residual <= 1e-12);
//! let error = (solution.pose.translation.vector - target.translation.vector).norm();
//! assert!(error < 1e-9);
//! assert!(solution.pose.rotation.angle_to(&target.rotation) < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Features
//!
//! - `std` (default): use the standard library's math. Without it the crate is `no_std` and uses
//!   `libm`.
//! - `serde`: configuration files: [`ThreePrpsParams`], [`StewartParams`] and [`ForwardConfig`]
//!   implement `Serialize` and `Deserialize`, read through the same validation (the mechanism is
//!   built), each length named `..._m` and each angle `..._rad`. Without `std`, too.
#![no_std]

mod error;
#[cfg(feature = "serde")]
mod files;
mod forward;
mod limits;
mod linear;
mod mechanism;
mod pose;
mod prps;
mod real;
mod stewart;

pub use error::KinematicsError;
pub use forward::{ForwardConfig, ForwardSolution};
pub use limits::JointLimits;
pub use mechanism::ParallelMechanism;
pub use pose::{JOINTS, Jacobian, Joints, Twist, apply_twist, pose_from_xyz_rpy};
pub use prps::{ThreePrps, ThreePrpsParams};
pub use real::default_tolerance;
pub use stewart::{StewartGough, StewartParams};
pub use stiction_core::{ConfigError, ErrorKind, Real};

/// The README's examples, compiled and run as doc tests (the crate documentation above is the
/// reference; the README is the package's page on crates.io).
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
