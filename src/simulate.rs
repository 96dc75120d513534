//! Simulation for the `lie` command: the library's request built from a spec file's system, and
//! the trajectory written as CSV or JSON. The integration, the pose and the watch on H and the
//! Casimirs are the library's ([`lie::dynamics::simulate`]).

pub use lie::dynamics::simulate::{
    circulation_of, on_se2, on_se3, Mass, Method, Pose3, Sample, SimError, Simulation, Sink, Start,
    Trajectory, Warning, Words, MAX_DOPRI_STEPS, MAX_DRIFT, MAX_ROWS, WARN_DRIFT,
};
use lie::spec_file::SystemModel;

use crate::error::CliError;

/// The request for a spec file's system, with the library's defaults.
pub fn simulation(s: &SystemModel) -> Simulation {
    Simulation::new(s.name.clone(), s.tensor.clone(), s.hamiltonian.clone())
}

/// The total masses of a neutrally buoyant body of this shape in a fluid of density 1.
pub fn body_mass(shape: &lie::body::Shape) -> Result<Mass, CliError> {
    let m = shape.masses(1.0, 1.0)?.total();
    Ok(Mass::Body(m.iter().flatten().copied().collect()))
}

/// The end of the JSON document.
pub const JSON_TAIL: &str = "]}\n";

/// A trajectory as the command writes it: CSV with a header line, or JSON `{"columns": [..],
/// "rows": [[..], ..]}`, numbers written shortest.
pub trait Table {
    /// The CSV header line, with its newline.
    fn csv_header(&self) -> String;
    /// One sample as a CSV line, with its newline.
    fn csv_line(&self, s: &Sample) -> String;
    /// CSV with a header line.
    fn to_csv(&self) -> String;
    /// The start of the JSON document, up to the first row: `{"columns": [..], "rows": [`.
    fn json_head(&self) -> String;
    /// One sample as a JSON array (a non-finite value is `null`).
    fn json_row(&self, s: &Sample) -> String;
    /// The JSON document.
    fn to_json(&self) -> String;
}

impl Table for Trajectory {
    fn csv_header(&self) -> String {
        format!("{}\n", self.columns().join(","))
    }

    fn csv_line(&self, s: &Sample) -> String {
        let cells: Vec<String> = self
            .row(s)
            .iter()
            .map(|x| crate::input::format_f64(*x))
            .collect();
        format!("{}\n", cells.join(","))
    }

    fn to_csv(&self) -> String {
        let mut out = self.csv_header();
        for s in &self.samples {
            out.push_str(&self.csv_line(s));
        }
        out
    }

    fn json_head(&self) -> String {
        format!(
            "{{\"columns\": {}, \"rows\": [",
            crate::json::to_string(&self.columns())
        )
    }

    fn json_row(&self, s: &Sample) -> String {
        crate::json::to_string(&self.row(s))
    }

    fn to_json(&self) -> String {
        let rows: Vec<String> = self.samples.iter().map(|s| self.json_row(s)).collect();
        format!("{}{}{}", self.json_head(), rows.join(", "), JSON_TAIL)
    }
}
