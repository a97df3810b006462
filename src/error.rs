//! The one error type of the crate.

use std::path::PathBuf;

/// Everything that can go wrong in `pathmodes`, with the context a user needs to fix it.
///
/// A variant that wraps another error exposes it as its [`source`](std::error::Error::source)
/// and leaves it out of its own message, so that printing the chain (`{:#}` of an
/// `anyhow::Error`, as the `pathmodes` binary and the Python exceptions do) names each
/// cause once:
///
/// ```
/// let e = pathmodes::Error::Io {
///     path: "missing.toml".into(),
///     source: std::io::Error::from(std::io::ErrorKind::NotFound),
/// };
/// assert_eq!(e.to_string(), "missing.toml");
/// let cause = std::error::Error::source(&e).map(ToString::to_string);
/// assert_eq!(cause.as_deref(), Some("entity not found"));
/// ```
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{path}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system error (the cause, not repeated in the message).
        #[source]
        source: std::io::Error,
    },
    /// A problem file could not be parsed.
    #[error("{path}: {message}")]
    Parse {
        /// The file.
        path: PathBuf,
        /// What the parser said (with line and column where it knows them).
        message: String,
    },
    /// A problem is well-formed but does not make sense.
    #[error("invalid problem: {message}")]
    InvalidProblem {
        /// What is wrong.
        message: String,
    },
    /// A state has the wrong number of coordinates for its space.
    #[error("{what}: expected {expected} coordinates for a {space} state, got {got}")]
    Dimension {
        /// Which state (e.g. "start").
        what: String,
        /// The space kind.
        space: String,
        /// Coordinates the space needs.
        expected: usize,
        /// Coordinates given.
        got: usize,
    },
    /// A start or goal state lies outside the space's bounds.
    #[error("{what} {state:?} is out of bounds of the {space} space")]
    OutOfBounds {
        /// Which state (e.g. "start").
        what: String,
        /// Its coordinates.
        state: Vec<f64>,
        /// The space kind.
        space: String,
    },
    /// A joint value of a start or goal lies beyond its limits by more than
    /// [`JOINT_TOLERANCE`](crate::io::JOINT_TOLERANCE).
    #[error("{what} joint {joint:?} at {value} is outside its limits [{lower}, {upper}]")]
    JointOutOfLimits {
        /// Which state (e.g. "start").
        what: String,
        /// The joint's name.
        joint: String,
        /// The value given.
        value: f64,
        /// The joint's lower limit.
        lower: f64,
        /// The joint's upper limit.
        upper: f64,
    },
    /// A start or goal state is in collision.
    #[error("{what} {state:?} is in collision with {obstacle}")]
    InCollision {
        /// Which state (e.g. "start").
        what: String,
        /// Its coordinates.
        state: Vec<f64>,
        /// A description of the obstacle it hits.
        obstacle: String,
    },
    /// An unknown space kind was named.
    #[error("unknown space kind {kind:?}; known kinds: {known}")]
    UnknownSpace {
        /// The kind that was asked for.
        kind: String,
        /// The kinds that exist.
        known: String,
    },
    /// A result could not be serialized.
    #[error("cannot serialize {what}: {message}")]
    Serialize {
        /// What was being written.
        what: String,
        /// The serializer's message.
        message: String,
    },
    /// A shape or pose of a robot body or an obstacle cannot be built.
    #[error("shape {what}: {message}")]
    Shape {
        /// Which shape (its name, or e.g. "obstacle 3").
        what: String,
        /// What is wrong.
        message: String,
    },
    /// A mesh file cannot be used (does not parse, is empty, has no convex hull).
    #[error("{path}: {message}")]
    Mesh {
        /// The mesh file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// The roadmap converged (M consecutive failures) without connecting start and goal.
    #[error(
        "no path from start to goal in {problem}: the roadmap failed {failures} times in a row \
         ({vertices} vertices) without connecting them"
    )]
    NoPath {
        /// The problem's name.
        problem: String,
        /// M, the consecutive failures after which the roadmap gave up.
        failures: u64,
        /// Roadmap vertices at the end.
        vertices: usize,
    },
    /// The user interrupted the work (Ctrl-C); what was found so far has been written.
    #[error("interrupted: {what}")]
    Interrupted {
        /// What was done with the results found so far.
        what: String,
    },
    /// `pathmodes verify` found a run that misses a required mode or reports a false one.
    #[error(
        "verification failed: {missed} required taut paths missed, {false_modes} modes not taut"
    )]
    Verification {
        /// Required taut paths no mode is.
        missed: usize,
        /// Modes that are no taut path.
        false_modes: usize,
    },
    /// An MCAP file cannot be written or read back (not MCAP, a missing channel, a message
    /// that is not the JSON its schema says).
    #[error("{path}: MCAP: {message}")]
    Mcap {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        message: String,
    },
    /// A result cannot be drawn (it lacks what a picture needs).
    #[error("cannot draw the result: {message}")]
    Render {
        /// What is missing or wrong.
        message: String,
    },
    /// Painting a picture failed (a drawing backend's error).
    #[error("painting the picture failed: {message}")]
    Draw {
        /// The backend's message.
        message: String,
    },
    /// A robot description (URDF/SRDF) refers to a link that does not exist.
    #[error("robot {robot:?}: {referrer} names link {link:?}, which is not defined")]
    MissingLink {
        /// The robot's name.
        robot: String,
        /// Who names it (e.g. "joint \"panda_joint1\" (child)" or "SRDF group \"arm\"").
        referrer: String,
        /// The missing link.
        link: String,
    },
    /// A robot description (URDF/SRDF, a mimic tag, a planning group) refers to a joint
    /// that does not exist (or cannot be used there).
    #[error("robot {robot:?}: {referrer} names joint {joint:?}, {problem}")]
    BadJointReference {
        /// The robot's name.
        robot: String,
        /// Who names it.
        referrer: String,
        /// The joint named.
        joint: String,
        /// What is wrong with it (e.g. "which is not defined").
        problem: String,
    },
    /// The joints of a URDF do not form one tree.
    #[error("robot {robot:?}: the links do not form a tree: {message}")]
    KinematicTree {
        /// The robot's name.
        robot: String,
        /// What is wrong: a cycle, several roots, a link with two parents.
        message: String,
        /// The links involved (the cycle, the roots, the link with two parents).
        links: Vec<String>,
    },
    /// A joint of a type the planner does not support (floating, planar, spherical) or
    /// with unusable numbers (limits, axis).
    #[error("robot {robot:?}: joint {joint:?}: {message}")]
    BadJoint {
        /// The robot's name.
        robot: String,
        /// The joint.
        joint: String,
        /// What is wrong.
        message: String,
    },
    /// A named planning group does not exist.
    #[error("robot {robot:?}: no planning group {group:?}; groups: {known}")]
    UnknownGroup {
        /// The robot's name.
        robot: String,
        /// The group asked for.
        group: String,
        /// The groups that exist.
        known: String,
    },
}

/// `Result` with the crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// The process exit code the `pathmodes` binary uses for this error.
    ///
    /// | code | meaning |
    /// |---|---|
    /// | 0 | success |
    /// | 1 | any other failure |
    /// | 2 | bad command line (unknown flag, missing argument) |
    /// | 3 | bad input: a file that does not parse or a problem that makes no sense |
    /// | 4 | a file could not be read or written |
    /// | 5 | no path: the roadmap converged without connecting start and goal |
    /// | 6 | `verify`: the run missed a required mode or reported a false one |
    /// | 130 | interrupted (Ctrl-C, 128 + SIGINT); the results found so far were written |
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Io { .. } => 4,
            Error::NoPath { .. } => 5,
            Error::Interrupted { .. } => 130,
            Error::Serialize { .. } | Error::Draw { .. } => 1,
            Error::Verification { .. } => 6,
            _ => 3,
        }
    }

    /// This error of reading a state, said of the state the reader was given as `what`
    /// (`"query.start"`, `"goal"`, …): a wrong number of coordinates names it in place of
    /// the generic "state", a senseless value is prefixed with it, other errors (a joint
    /// out of its limits, which names the joint) stay as they are.
    ///
    /// ```
    /// use pathmodes::Error;
    /// let short = Error::Dimension { what: "state".into(), space: "plane".into(), expected: 2, got: 3 };
    /// let Error::Dimension { what, .. } = short.of_state("query.goal") else { panic!() };
    /// assert_eq!(what, "query.goal");
    /// let bad = Error::InvalidProblem { message: "plane state [NaN, 1.0] has a non-finite coordinate".into() };
    /// assert!(bad.of_state("query.start").to_string().contains("query.start: plane state"));
    /// ```
    pub fn of_state(self, what: &str) -> Error {
        match self {
            Error::Dimension {
                space,
                expected,
                got,
                ..
            } => Error::Dimension {
                what: what.into(),
                space,
                expected,
                got,
            },
            Error::InvalidProblem { message } => invalid(format!("{what}: {message}")),
            other => other,
        }
    }
}

/// An [`Error::InvalidProblem`] saying `message`: the readers' error for a description
/// that parses but makes no sense.
pub(crate) fn invalid(message: String) -> Error {
    Error::InvalidProblem { message }
}
