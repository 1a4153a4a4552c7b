//! The search for a wheelchair movement after which the camera sees an object: candidates in
//! order of cost, cheap rejections first, and every suggestion checked with
//! [`Twin::visibility`] before it is offered.
//!
//! The candidates are base poses on a grid of offsets in the robot's own frame (so a suggestion is
//! "30 cm to your left", not a world coordinate) combined with heading changes in steps of
//! `yaw_step_deg`. Range and occlusion depend only on where the camera is, not on where it
//! looks, so for each grid position the search tests them once and then takes the smallest turn
//! on the yaw grid that brings the centre into view. Positions are visited in order of their
//! driving cost, starting with the current one (turning in place, the cheapest movement for a
//! wheelchair user), and the search stops as soon as driving alone costs more than the best
//! pose found. That returns exactly the cheapest visible candidate of the full grid, which the
//! tests compare with a brute-force scan.

use super::geometry::{self, Aabb};
use super::{Pose, Twin, Visibility, describe_movement};
use nalgebra::Point3;

/// The limits and weights of [`Twin::find_viewpoint`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewpointOptions {
    /// The farthest the base may drive, metres, straight-line from where it is (default 2.5).
    pub max_translation: f64,
    /// The grid of driving offsets, metres, along the robot's forward and left axes (default 0.1).
    pub grid_step: f64,
    /// Heading changes are multiples of this, degrees (default 5).
    pub yaw_step_deg: f64,
    /// The largest heading change either way, degrees (default 180: any heading).
    pub max_turn_deg: f64,
    /// The wheelchair's footprint on the floor is a circle of this radius, metres (default 0.45:
    /// a power wheelchair is about 0.65 m wide and 1.1 m long; a circle around its turning centre
    /// of 0.45 m covers the body, not the footrests, so it errs towards suggesting a pose that is
    /// tight rather than refusing a good one).
    pub footprint_radius: f64,
    /// Cost of driving, per metre (default 1.0).
    pub cost_per_metre: f64,
    /// Cost of turning, per radian (default 0.3: a half turn costs about as much as driving
    /// 0.94 m, because turning in place is easier for a wheelchair user than driving).
    pub cost_per_radian: f64,
    /// Prefer a pose from which the arm also reaches the object when it costs at most this much
    /// more than the cheapest (default `Some(0.2)`, i.e. 20 cm more driving or about 38° more
    /// turning): seeing the object is usually so that the arm can act on it. `None` turns the
    /// preference off.
    pub reach_slack: Option<f64>,
}

impl Default for ViewpointOptions {
    fn default() -> Self {
        ViewpointOptions {
            max_translation: 2.5,
            grid_step: 0.1,
            yaw_step_deg: 5.0,
            max_turn_deg: 180.0,
            footprint_radius: 0.45,
            cost_per_metre: 1.0,
            cost_per_radian: 0.3,
            reach_slack: Some(0.2),
        }
    }
}

impl ViewpointOptions {
    /// The cost of a movement `[dx, dy, dyaw_deg]`: metres driven (straight line) times
    /// `cost_per_metre` plus radians turned times `cost_per_radian`.
    pub fn cost(&self, [dx, dy, dyaw_deg]: [f64; 3]) -> f64 {
        dx.hypot(dy) * self.cost_per_metre + dyaw_deg.to_radians().abs() * self.cost_per_radian
    }

    /// The driving offsets `[dx, dy]` of the grid within `max_translation`, in the order the
    /// search visits them: by distance, then forward before backward, then left before right.
    /// Offsets are rounded to the micrometre so that a suggestion reads `0.3`, not
    /// `0.30000000000000004`.
    pub fn offsets(&self) -> Vec<[f64; 2]> {
        self.cells().into_iter().map(|c| self.offset(c)).collect()
    }

    /// The grid cells `(i, j)` (multiples of `grid_step` forward and left) of [`Self::offsets`].
    fn cells(&self) -> Vec<(i64, i64)> {
        if !(self.grid_step > 0.0 && self.max_translation >= 0.0) {
            return vec![(0, 0)];
        }
        let n = self.grid_radius();
        let limit = self.max_translation + 1e-9;
        let mut cells: Vec<(i64, i64)> = Vec::new();
        for i in -n..=n {
            for j in -n..=n {
                if ((i * i + j * j) as f64).sqrt() * self.grid_step <= limit {
                    cells.push((i, j));
                }
            }
        }
        // Exact integer distances keep the order independent of rounding.
        cells.sort_by_key(|&(i, j)| (i * i + j * j, -i, -j));
        cells
    }

    /// The largest grid index along an axis.
    fn grid_radius(&self) -> i64 {
        if self.grid_step > 0.0 { (self.max_translation.max(0.0) / self.grid_step + 1e-9).floor() as i64 } else { 0 }
    }

    fn offset(&self, (i, j): (i64, i64)) -> [f64; 2] {
        let round = |v: f64| (v * 1e6).round() / 1e6;
        [round(i as f64 * self.grid_step), round(j as f64 * self.grid_step)]
    }

    /// The heading changes of the yaw grid within `max_turn_deg`, smallest first (left before
    /// right on a tie).
    pub fn turns(&self) -> Vec<f64> {
        let mut turns = vec![0.0];
        if self.yaw_step_deg > 0.0 {
            let n = (self.max_turn_deg.min(180.0) / self.yaw_step_deg + 1e-9).floor() as i64;
            for k in 1..=n {
                let turn = k as f64 * self.yaw_step_deg;
                turns.push(turn);
                // A half turn either way is the same pose.
                if turn < 180.0 - 1e-9 {
                    turns.push(-turn);
                }
            }
        }
        turns
    }
}

/// A suggested movement of the wheelchair, checked in the twin.
#[derive(Debug, Clone, PartialEq)]
pub struct Movement {
    /// The pose to move to, in the twin's frame: `[x, y, yaw_degrees]`.
    pub pose: [f64; 3],
    /// The movement in the ROBOT's frame at its current pose, as the person in the wheelchair acts
    /// on it: `[dx, dy, dyaw_degrees]` with dx forward, dy to the left, dyaw counter-clockwise (to
    /// the left) positive. `Pose::moved(base_delta)` of the current pose gives `pose`.
    pub base_delta: [f64; 3],
    /// The movement in words, from [`describe_movement`].
    pub text: String,
    /// [`ViewpointOptions::cost`] of `base_delta`.
    pub cost: f64,
    /// Whether the arm reaches the object from `pose`.
    pub within_reach: bool,
}

/// Why no movement within the limits lets the camera see the object.
#[derive(Debug, Clone, PartialEq)]
pub enum NoViewpointReason {
    /// The twin has no object of that id.
    UnknownId,
    /// The object's centre is inside that box (a truth object's id or an obstacle's name), so
    /// every line of sight crosses it.
    Inside { container: String },
    /// From every pose that is in range and has room, the line of sight is blocked; `by` is the
    /// box blocking it (nearest the camera) most often, from `poses` of the `of` blocked positions.
    Blocked { by: String, poses: usize, of: usize },
    /// Every position within range collides with a box.
    NoRoom,
    /// The turns allowed do not bring it into view from any clear position.
    TurnLimit,
    /// No position within the limits is within the camera's range; `distance` is the nearest the
    /// camera gets to the centre, metres.
    TooFar { distance: f64 },
}

/// Why nothing helps, with a sentence for the person.
#[derive(Debug, Clone, PartialEq)]
pub struct NoViewpoint {
    pub reason: NoViewpointReason,
    /// A clause such as "it is inside the cabinet": the caller frames it.
    pub text: String,
}

/// The answer of [`Twin::find_viewpoint`].
#[derive(Debug, Clone, PartialEq)]
pub enum ViewpointSearch {
    /// The camera already sees it from the current pose: no movement needed.
    AlreadyVisible,
    /// The cheapest movement after which it is seen (verified with [`Twin::visibility`]).
    Found(Movement),
    /// No movement within the limits helps.
    NotFound(NoViewpoint),
}

impl Twin {
    /// Searches for the cheapest movement of the base (see [`ViewpointOptions::cost`]) after
    /// which the camera sees the object `id`, starting from the twin's current base pose.
    ///
    /// The returned [`Movement::base_delta`] is in the robot's own frame at its current pose:
    /// dx forward, dy to the left, dyaw counter-clockwise positive, degrees. Only positions of
    /// [`Twin::reachable_offsets`] are considered: the wheelchair fits there and can get there
    /// without going through a box.
    pub fn find_viewpoint(&self, id: &str, options: &ViewpointOptions) -> ViewpointSearch {
        self.find_viewpoint_from(self.base, id, options)
    }

    /// [`Twin::find_viewpoint`] from another base pose.
    pub fn find_viewpoint_from(&self, base: Pose, id: &str, options: &ViewpointOptions) -> ViewpointSearch {
        let Some(target) = self.object_index(id) else {
            let text = format!("there is no object `{}` in the twin", id.trim());
            return ViewpointSearch::NotFound(NoViewpoint { reason: NoViewpointReason::UnknownId, text });
        };
        if self.visibility_of(base, target) == Visibility::Visible {
            return ViewpointSearch::AlreadyVisible;
        }
        let centre = self.objects[target].centre;
        // A centre inside another box is hidden from everywhere: no search needed.
        if let Some(container) = (0..self.boxes.len()).find(|&i| i != target && self.boxes[i].encloses(&centre)) {
            let text = format!("it is inside the {}", self.box_words(container));
            return ViewpointSearch::NotFound(NoViewpoint {
                reason: NoViewpointReason::Inside { container: self.box_name(container).to_owned() },
                text,
            });
        }
        let (cells, reachable) = self.reachable_cells(base, options);
        let search = Search { twin: self, options, base, target, centre, turns: options.turns() };
        search.run(&cells, &reachable)
    }

    /// The driving offsets (robot frame, as [`ViewpointOptions::offsets`], in its order) where the
    /// wheelchair may end up: its footprint (a circle of `footprint_radius`) overlaps no truth
    /// box's or obstacle's footprint on the floor, and it is connected to the current position by
    /// a chain of such grid cells, each a step forward, back, left or right of the last (so a
    /// suggestion never passes through a wall). The current position is always included, since
    /// the wheelchair already stands there and turning in place sweeps the same circle; a box its
    /// footprint already overlaps there is only kept from being approached further.
    ///
    /// Connection is what is checked, not the driving: the cost stays the straight-line distance,
    /// and a pose behind a corner is described as its offset.
    pub fn reachable_offsets(&self, base: Pose, options: &ViewpointOptions) -> Vec<[f64; 2]> {
        let (cells, reachable) = self.reachable_cells(base, options);
        cells.into_iter().zip(reachable).filter(|(_, r)| *r).map(|(c, _)| options.offset(c)).collect()
    }

    /// The grid cells in visit order and, for each, whether it is reachable.
    fn reachable_cells(&self, base: Pose, options: &ViewpointOptions) -> (Vec<(i64, i64)>, Vec<bool>) {
        let cells = options.cells();
        let n = options.grid_radius();
        let side = (2 * n + 1) as usize;
        // A dense square over the disk: the index of each cell in `cells`, if it is in the disk.
        let slot = |(i, j): (i64, i64)| ((i + n) as usize) * side + (j + n) as usize;
        let mut index = vec![usize::MAX; side * side];
        for (k, &c) in cells.iter().enumerate() {
            index[slot(c)] = k;
        }
        let radius = options.footprint_radius;
        // Scene boxes are coarse, and a scene may put the wheelchair overlapping one (its chair
        // against the sofa's box). Such a box must not trap it: a cell is free of it when the
        // wheelchair there is no nearer to it than at the start, so it can back away or slide
        // along it, never further into it.
        let start = base.position();
        let allowed: Vec<f64> = self.boxes.iter().map(|b: &Aabb| b.footprint_distance(&start).min(radius)).collect();
        let free: Vec<bool> = cells
            .iter()
            .map(|&c| {
                let [dx, dy] = options.offset(c);
                let floor = base.moved([dx, dy, 0.0]).position();
                c == (0, 0)
                    || self.boxes.iter().zip(&allowed).all(|(b, &allowed)| b.footprint_distance(&floor) >= allowed)
            })
            .collect();
        let mut reachable = vec![false; cells.len()];
        let mut queue = std::collections::VecDeque::new();
        if let Some(start) = cells.iter().position(|&c| c == (0, 0)) {
            reachable[start] = true;
            queue.push_back((0_i64, 0_i64));
        }
        while let Some((i, j)) = queue.pop_front() {
            for next in [(i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)] {
                if next.0.abs() > n || next.1.abs() > n {
                    continue;
                }
                let k = index[slot(next)];
                if k != usize::MAX && free[k] && !reachable[k] {
                    reachable[k] = true;
                    queue.push_back(next);
                }
            }
        }
        (cells, reachable)
    }
}

/// One search's fixed inputs.
struct Search<'a> {
    twin: &'a Twin,
    options: &'a ViewpointOptions,
    base: Pose,
    target: usize,
    centre: Point3<f64>,
    turns: Vec<f64>,
}

/// What became of the positions that did not give a pose, for the reason when nothing helps.
#[derive(Default)]
struct Tally {
    out_of_range: usize,
    nearest: Option<f64>,
    no_turn: usize,
    unreachable: usize,
    /// Per box index, how many positions it blocked first.
    blocked: Vec<usize>,
}

impl Search<'_> {
    fn run(&self, cells: &[(i64, i64)], reachable: &[bool]) -> ViewpointSearch {
        let twin = self.twin;
        let options = self.options;
        // Without the preference, nothing dearer than the cheapest is wanted.
        let slack = options.reach_slack.unwrap_or(0.0).max(0.0);
        let mut best: Option<Movement> = None;
        let mut best_in_reach: Option<Movement> = None;
        let mut tally = Tally { blocked: vec![0; twin.boxes().len()], ..Tally::default() };
        for (&cell, &reachable) in cells.iter().zip(reachable) {
            let [dx, dy] = options.offset(cell);
            // Nothing costs less than its driving: once that exceeds what could still be chosen,
            // no later position can be.
            let driving = dx.hypot(dy) * options.cost_per_metre;
            let bound = match &best {
                Some(b) => (b.cost + slack).min(best_in_reach.as_ref().map_or(f64::INFINITY, |r| r.cost)),
                None => f64::INFINITY,
            };
            if driving > bound + 1e-12 {
                break;
            }
            // The cheap tests first: range and field of view are a few multiplications.
            let floor = self.base.moved([dx, dy, 0.0]).position();
            let camera = twin.camera_at(floor);
            let distance = (self.centre - camera).norm();
            if distance > twin.camera().range + geometry::TOUCH {
                tally.out_of_range += 1;
                tally.nearest = Some(tally.nearest.map_or(distance, |n| n.min(distance)));
                continue;
            }
            if !reachable {
                tally.unreachable += 1;
                continue;
            }
            // Bearing relative to the current heading; a turn by `t` subtracts `t` from it.
            let bearing = twin.bearing(&camera, &self.centre, self.base.yaw_deg);
            let mut turns = self.turns.iter().copied().filter(|t| twin.in_view(geometry::wrap_degrees(bearing - t)));
            let Some(first_turn) = turns.next() else {
                tally.no_turn += 1;
                continue;
            };
            if driving + first_turn.to_radians().abs() * options.cost_per_radian > bound + 1e-12 {
                continue;
            }
            // Occlusion last: a pass over every box.
            if best.is_none() {
                // Until something is found, keep which box blocks: the reason if nothing is.
                if let Some(by) = twin.nearest_blocker(&camera, self.target) {
                    tally.blocked[by] += 1;
                    continue;
                }
            } else if !twin.line_clear(&camera, self.target) {
                continue;
            }
            // The check the person is promised: the twin sees it from exactly this pose. A turn
            // that passed the bearing test only by rounding gives way to the next.
            let Some(movement) =
                std::iter::once(first_turn).chain(turns).find_map(|turn| self.verified([dx, dy, turn]))
            else {
                continue;
            };
            if movement.within_reach && best_in_reach.as_ref().is_none_or(|r| movement.cost < r.cost) {
                best_in_reach = Some(movement.clone());
            }
            if best.as_ref().is_none_or(|b| movement.cost < b.cost) {
                best = Some(movement);
            }
        }
        match (best, best_in_reach) {
            (Some(b), Some(r)) if options.reach_slack.is_some() && r.cost <= b.cost + slack + 1e-12 => {
                ViewpointSearch::Found(r)
            }
            (Some(b), _) => ViewpointSearch::Found(b),
            (None, _) => ViewpointSearch::NotFound(self.nothing_helps(&tally)),
        }
    }

    /// The movement to that delta if the twin confirms the camera sees the target from there.
    fn verified(&self, delta: [f64; 3]) -> Option<Movement> {
        let pose = self.base.moved(delta);
        (self.twin.visibility_of(pose, self.target) == Visibility::Visible).then(|| Movement {
            pose: pose.to_array(),
            base_delta: delta,
            text: describe_movement(delta),
            cost: self.options.cost(delta),
            within_reach: self.twin.within_reach(pose, &self.twin.objects()[self.target].id),
        })
    }

    fn nothing_helps(&self, tally: &Tally) -> NoViewpoint {
        let twin = self.twin;
        let limit = self.options.max_translation;
        let blocked: usize = tally.blocked.iter().sum();
        // The most frequent blocker; the first in box order on a tie, for determinism.
        let top = (0..tally.blocked.len())
            .filter(|&i| tally.blocked[i] > 0)
            .max_by_key(|&i| (tally.blocked[i], usize::MAX - i));
        if let Some(by) = top {
            return NoViewpoint {
                reason: NoViewpointReason::Blocked {
                    by: twin.box_name(by).to_owned(),
                    poses: tally.blocked[by],
                    of: blocked,
                },
                text: format!("the {} is in the way from everywhere I could move within {limit} m", twin.box_words(by)),
            };
        }
        if tally.unreachable > 0 {
            return NoViewpoint {
                reason: NoViewpointReason::NoRoom,
                text: format!("there is no room for the wheelchair where I could see it within {limit} m"),
            };
        }
        if tally.no_turn > 0 {
            return NoViewpoint {
                reason: NoViewpointReason::TurnLimit,
                text: format!("I would have to turn more than {}°", self.options.max_turn_deg),
            };
        }
        let distance = tally.nearest.unwrap_or(f64::INFINITY);
        NoViewpoint {
            reason: NoViewpointReason::TooFar { distance },
            text: format!(
                "it is too far away: within {limit} m I get no closer than {distance:.1} m, and my camera sees {} m",
                twin.camera().range
            ),
        }
    }
}
