//! The report of a scenario study as text (what `pickarm optimize` prints): variables
//! in the files' units, metrics in SI.
use super::metric::labelled;
use super::report::{CodesignReport, DesignRecord};
use super::study::CodesignStudy;

/// A number with up to 6 significant decimals, trailing zeros dropped.
fn num(v: f64) -> String {
    if !v.is_finite() {
        return "-".into();
    }
    let s = format!("{:.6}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

impl CodesignReport {
    /// The report as text.
    pub fn to_text(&self, study: &CodesignStudy) -> String {
        let mut out = format!(
            "Study {} (scenario {}, arm {}): NSGA-II, population {}, {} generations, seed {}\n",
            self.study, self.scenario, self.model, self.population, self.generations, self.seed
        );
        let objectives: Vec<String> = self
            .objectives
            .iter()
            .map(|o| {
                format!(
                    "{} ({}, {})",
                    o.metric.name(),
                    if o.sense == super::metric::Sense::Max {
                        "max"
                    } else {
                        "min"
                    },
                    o.unit
                )
            })
            .collect();
        out.push_str(&format!("Objectives: {}\n", objectives.join(", ")));
        if !self.constraints.is_empty() {
            let c: Vec<String> = self.constraints.iter().map(|c| c.describe()).collect();
            out.push_str(&format!("Constraints: {}\n", c.join(", ")));
        }
        out.push_str(&format!(
            "Evaluated {} designs ({} infeasible); front of {} designs\n",
            self.evaluations,
            self.infeasible,
            self.pareto.len()
        ));
        match self.hypervolume {
            Some(hv) => out.push_str(&format!(
                "Hypervolume {} against the reference point ({}) [{}]\n",
                num(hv),
                self.reference_point
                    .iter()
                    .map(|r| num(*r))
                    .collect::<Vec<_>>()
                    .join(", "),
                self.reference_source.join(", ")
            )),
            None => {
                out.push_str("No feasible design: the front lists the designs of least violation\n")
            }
        }
        out.push('\n');
        out.push_str(&self.front_table(study));
        if let Some(c) = self.chosen_design() {
            out.push_str(&format!(
                "\nChosen (the knee of the front): design {}: {}\n",
                c.design.map_or("-".into(), |d| d.to_string()),
                study.describe(&c.values)
            ));
            out.push_str(&format!("  {}\n", metrics_line(c)));
        }
        out.push_str(&format!(
            "As written: {}\n  {}\n",
            study.describe(&self.base.values),
            metrics_line(&self.base)
        ));
        if let Some(r) = &self.base.reason {
            out.push_str(&format!("  infeasible: {r}\n"));
        }
        out
    }

    /// The front as a table: design, variables (files' units), metrics (SI).
    fn front_table(&self, study: &CodesignStudy) -> String {
        let mut header = vec!["design".to_string()];
        header.extend(study.variables.iter().map(|v| labelled(&v.name, &v.unit)));
        header.extend(study.metrics.iter().map(|m| labelled(m.name(), m.unit())));
        let rows: Vec<Vec<String>> = self
            .pareto
            .iter()
            .map(|d| {
                let mut row = vec![d.design.map_or("-".into(), |i| i.to_string())];
                row.extend(d.values.iter().map(|v| num(*v)));
                row.extend(d.metrics.0.iter().map(|(_, v)| num(*v)));
                row
            })
            .collect();
        crate::text::table(&header, &rows, 0)
    }
}

/// `fruit_per_hour = 412.3 1/h, reach_sum = 1.05 m`.
fn metrics_line(d: &DesignRecord) -> String {
    d.metrics
        .0
        .iter()
        .map(|(k, v)| format!("{k} = {}", num(*v)))
        .collect::<Vec<_>>()
        .join(", ")
}
