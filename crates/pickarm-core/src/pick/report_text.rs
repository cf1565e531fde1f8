//! [`PickReport`] as text: what `pickarm pick` prints.
use std::fmt::Write;

use super::report::PickReport;
use super::task::PickTask;

impl PickReport {
    /// The order rule as the scenario file names it (`given`, `nearest`, `optimized`).
    pub fn order_name(&self) -> &'static str {
        use super::scenario::PickOrder;
        match self.order_rule {
            PickOrder::Given => "given",
            PickOrder::Nearest => "nearest",
            PickOrder::Optimized => "optimized",
        }
    }

    /// The answer: harvest, time, throughput, the order comparison, the breakdown, the
    /// unpicked fruit with their reasons, and the warnings; `task` is the run's.
    pub fn to_text(&self, task: &PickTask) -> String {
        let r = self;
        let mut s = String::new();
        let stops = task.scenario.platform_stops.len().max(1);
        let _ = writeln!(
            s,
            "scenario `{}`: arm `{}` ({} joints), {} fruit, {} platform stop{}",
            r.scenario,
            r.model,
            task.model.dof(),
            r.fruits,
            stops,
            if stops == 1 { "" } else { "s" }
        );
        let _ = writeln!(
            s,
            "picked {} of {} ({:.1} %) in {:.1} s",
            r.picked,
            r.fruits,
            100.0 * r.harvest_rate,
            r.total_time
        );
        if let Some(c) = r.mean_cycle_time {
            let _ = writeln!(
                s,
                "cycle time {:.2} s per fruit, {:.0} fruit per hour",
                c, r.fruit_per_hour
            );
        }
        let o = &r.order_times;
        let _ = writeln!(
            s,
            "order `{}`: given {:.1} s, nearest {:.1} s, optimized {:.1} s",
            r.order_name(),
            o.given,
            o.nearest,
            o.optimized
        );
        s.push_str(&self.breakdown_text());
        s.push_str(&self.unpicked_text());
        for w in &r.warnings {
            let _ = writeln!(s, "warning: {w}");
        }
        s
    }

    /// The time by segment kind with each kind's share (nothing for an empty run).
    fn breakdown_text(&self) -> String {
        let mut s = String::new();
        if self.total_time > 0.0 {
            let _ = writeln!(s, "time breakdown:");
            for (kind, secs) in &self.breakdown {
                let _ = writeln!(
                    s,
                    "  {:<9} {:>8.2} s  {:>5.1} %",
                    kind.name(),
                    secs,
                    100.0 * secs / self.total_time
                );
            }
        }
        s
    }

    /// The fruit not picked, each with its reason (nothing when every fruit is).
    fn unpicked_text(&self) -> String {
        let mut s = String::new();
        let unpicked: Vec<_> = self.picks.iter().filter(|p| !p.picked).collect();
        if !unpicked.is_empty() {
            let _ = writeln!(s, "not picked ({}):", unpicked.len());
            for p in unpicked {
                let _ = writeln!(
                    s,
                    "  {}: {} ({})",
                    p.id,
                    p.reason.as_deref().unwrap_or("?"),
                    p.detail.as_deref().unwrap_or("")
                );
            }
        }
        s
    }
}
