//! A shadowed search: one navigator (the driver, say a trained ANFIS model) steers the robot
//! while another (the teacher, an instructor) sees the same readings every step and only
//! records what it would have commanded. This is the data-collection step of DAgger (Ross,
//! Gordon and Bagnell 2011): an imitator drifts into states its instructor never visited,
//! and labelling those states with the instructor's commands teaches it the way back.

use std::sync::{Arc, Mutex};

use nalgebra::Point2;

use super::{Decision, Navigator, Phase};
use crate::sim::Readings;

/// The teacher's command at every decision, in order (rad); `None` once the teacher has
/// declared a source (its commands then say nothing about searching).
pub type Labels = Arc<Mutex<Vec<Option<f64>>>>;

/// A driver steering and a teacher labelling.
pub struct Shadowed {
    driver: Box<dyn Navigator>,
    teacher: Box<dyn Navigator>,
    labels: Labels,
}

impl Shadowed {
    /// The navigator and the log its teacher's commands go to.
    pub fn new(driver: Box<dyn Navigator>, teacher: Box<dyn Navigator>) -> (Self, Labels) {
        let labels = Labels::default();
        let nav = Self {
            driver,
            teacher,
            labels: Arc::clone(&labels),
        };
        (nav, labels)
    }
}

impl Navigator for Shadowed {
    fn name(&self) -> &str {
        self.driver.name()
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        let t = self.teacher.decide(r);
        let label = (t.phase != Phase::Declared && t.psi_c.is_finite()).then_some(t.psi_c);
        // A poisoned lock only means another episode's thread panicked; the log is ours alone.
        match self.labels.lock() {
            Ok(mut l) => l.push(label),
            Err(p) => p.into_inner().push(label),
        }
        self.driver.decide(r)
    }

    fn map(&self) -> Option<super::MapView<'_>> {
        self.driver.map()
    }

    // The driver's estimate only: a teacher's declaration does not end the driver's search.
    fn estimate(&self) -> Option<Point2<f64>> {
        self.driver.estimate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Fixed(f64, Phase, &'static str);
    impl Navigator for Fixed {
        fn name(&self) -> &str {
            self.2
        }
        fn decide(&mut self, _: &Readings) -> Decision {
            Decision {
                psi_c: self.0,
                phase: self.1,
            }
        }
    }

    #[test]
    fn the_driver_steers_and_the_teacher_is_logged() {
        let (mut nav, labels) = Shadowed::new(
            Box::new(Fixed(0.2, Phase::Anfis, "anfis")),
            Box::new(Fixed(-0.7, Phase::Surge, "moth")),
        );
        let d = nav.decide(&Readings::default());
        nav.decide(&Readings::default());
        assert_eq!(d.psi_c, 0.2);
        assert_eq!(d.phase, Phase::Anfis);
        assert_eq!(nav.name(), "anfis");
        assert_eq!(*labels.lock().unwrap(), vec![Some(-0.7), Some(-0.7)]);
    }

    #[test]
    fn a_declared_teacher_labels_nothing() {
        let (mut nav, labels) = Shadowed::new(
            Box::new(Fixed(0.2, Phase::Anfis, "anfis")),
            Box::new(Fixed(0.0, Phase::Declared, "moth")),
        );
        nav.decide(&Readings::default());
        assert_eq!(*labels.lock().unwrap(), vec![None]);
        assert_eq!(nav.estimate(), None);
    }
}
