//! Unknown terrain: the known map the robot plans on, grown by its laser ([`crate::sensor`]).

use super::*;

impl Navigator {
    /// Switches unknown terrain on (the robot forgets the map and starts seeing it with its
    /// laser; a new episode) or off (it knows the true map again).
    pub fn set_unknown_terrain(&mut self, on: bool) {
        if on == self.unknown.is_some() {
            return;
        }
        let size = self.encoder.size();
        if on {
            let u = Unknown::new(self.grid.clone());
            self.grid = u.blank();
            self.unknown = Some(u);
        } else if let Some(u) = self.unknown.take() {
            self.grid = u.truth;
        }
        self.visits.fill(0);
        self.encoder = Encoder::new(&self.grid, &self.visits, size).expect("size already valid");
        self.map_version += 1;
        self.truth_version += 1;
        self.new_episode();
        self.sense();
        self.status = self.current_status();
    }

    /// In unknown terrain, which cells the robot has seen (row-major).
    pub fn seen(&self) -> Option<&[bool]> {
        self.unknown.as_ref().map(|u| u.seen.as_slice())
    }

    /// Unknown terrain: where the rays of a laser scan from the robot's cell and heading end
    /// ([`crate::sensor::Laser::fan`]), what the next step's scan will reveal up to; `None`
    /// when the terrain is known.
    pub fn laser_fan(&self) -> Option<Vec<glam::DVec2>> {
        let u = self.unknown.as_ref()?;
        Some(u.laser.fan(&u.truth, self.agent, self.heading.degrees()))
    }

    /// Unknown terrain: the laser scan the next step begins with, taken now, so that what it
    /// reveals is on the known map before the step (training labels what the step will see).
    /// The step's own scan then reveals nothing more: the robot has not moved or turned.
    pub fn look(&mut self) {
        self.sense();
    }

    /// Unknown terrain: one laser scan from the robot; what it reveals goes into the known map.
    pub(super) fn sense(&mut self) {
        let Some(u) = self.unknown.as_mut() else {
            return;
        };
        let hits = u.laser.scan(&u.truth, self.agent, self.heading.degrees());
        let here = self.grid.index(self.agent);
        u.seen[here] = true;
        for (c, blocked) in hits {
            u.seen[self.grid.index(c)] = true;
            if self.grid.set_blocked(c, blocked) {
                self.encoder.set_blocked(c, blocked);
                self.map_version += 1;
            }
        }
    }

    /// Unknown terrain: the robot learns cell `c` (it bumped into it).
    pub(super) fn learn(&mut self, c: Cell) {
        let Some(u) = self.unknown.as_mut() else {
            return;
        };
        let i = self.grid.index(c);
        u.seen[i] = true;
        let blocked = u.truth.is_blocked(c);
        if self.grid.set_blocked(c, blocked) {
            self.encoder.set_blocked(c, blocked);
            self.map_version += 1;
        }
    }
}
