//! A movement in words a wheelchair user acts on: "drive about 40 cm to your left, then turn
//! slightly right".
//!
//! Rounded as a person would estimate: distances to the nearest 10 cm below 1 m and to the nearest
//! half metre from 1 m, angles to the nearest 5°, "slightly" below 15°. The driving comes first,
//! then the turn, because the suggestion was searched that way: the pose is reached by moving the
//! base and then turning it.

/// Describes a movement `[dx, dy, dyaw_deg]` in the robot's own frame (dx forward, dy to the
/// left, dyaw counter-clockwise positive), as [`super::Movement::base_delta`] gives it. A part
/// that rounds to nothing is left out; with nothing left, "stay where you are".
pub fn describe_movement([dx, dy, dyaw_deg]: [f64; 3]) -> String {
    let forward = distance(dx.abs());
    let sideways = distance(dy.abs());
    let side = if dy > 0.0 { "to your left" } else { "to your right" };
    let drive = match (forward, sideways) {
        (Some(f), None) if dx > 0.0 => Some(format!("drive about {f} forward")),
        (Some(f), None) => Some(format!("back up about {f}")),
        (None, Some(s)) => Some(format!("drive about {s} {side}")),
        (Some(f), Some(s)) => {
            let way = if dx > 0.0 { "forward" } else { "backward" };
            Some(format!("drive about {f} {way} and {s} {side}"))
        }
        (None, None) => None,
    };
    let turn = turn(dyaw_deg);
    match (drive, turn) {
        (Some(d), Some(t)) => format!("{d}, then {t}"),
        (Some(d), None) => d,
        (None, Some(t)) => t,
        (None, None) => "stay where you are".to_owned(),
    }
}

/// A distance in metres as said, or `None` when it rounds to nothing.
fn distance(metres: f64) -> Option<String> {
    let centimetres = (metres * 10.0).round() * 10.0;
    if centimetres == 0.0 {
        None
    } else if centimetres < 100.0 {
        Some(format!("{centimetres:.0} cm"))
    } else {
        // 0.96 m rounds to 100 cm and so is said as "1 m", like everything from 1 m on.
        let halves = (metres * 2.0).round() / 2.0;
        Some(if halves.fract() == 0.0 { format!("{halves:.0} m") } else { format!("{halves:.1} m") })
    }
}

/// A heading change in degrees as said, or `None` when it rounds to nothing.
fn turn(degrees: f64) -> Option<String> {
    let rounded = (degrees.abs() / 5.0).round() * 5.0;
    let side = if degrees > 0.0 { "left" } else { "right" };
    if rounded == 0.0 {
        None
    } else if rounded < 15.0 {
        Some(format!("turn slightly {side}"))
    } else if rounded >= 180.0 {
        Some("turn around".to_owned())
    } else {
        Some(format!("turn about {rounded:.0}° to your {side}"))
    }
}
