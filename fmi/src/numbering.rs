//! How each FMI version numbers the variables (value references are the FMU's to choose).
//!
//! FMI 2 numbers the table's rows from 0. FMI 3 numbers every variable by its one-based position in
//! ModelVariables, where the independent variable `time` comes first: `time` is 1 and row i is i + 2. FMI 3
//! ModelStructure elements name variables by value reference, and OMSimulator (v3.0.0-114) reads them as FMI 2's
//! one-based ModelVariables indices; with value references equal to positions, both readings agree.

/// A variable numbering.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Numbering {
    /// FMI 2.0: row i is value reference i.
    Fmi2,
    /// FMI 3.0: `time` is 1, row i is i + 2.
    Fmi3,
}

/// What a value reference names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reference {
    /// A row of the table.
    Row(usize),
    /// FMI 3's independent variable `time`.
    Time,
    /// Nothing of this model.
    Unknown,
}

impl Numbering {
    /// The value reference of table row `row`.
    pub fn vr(self, row: usize) -> u32 {
        match self {
            Numbering::Fmi2 => row as u32,
            Numbering::Fmi3 => row as u32 + 2,
        }
    }

    /// The value reference of `time` (FMI 3 only).
    pub fn time(self) -> Option<u32> {
        match self {
            Numbering::Fmi2 => None,
            Numbering::Fmi3 => Some(1),
        }
    }

    /// What `vr` names in a table of `rows` rows.
    pub fn resolve(self, vr: u32, rows: usize) -> Reference {
        if Some(vr) == self.time() {
            return Reference::Time;
        }
        let first = self.vr(0);
        match vr.checked_sub(first).map(|row| row as usize) {
            Some(row) if row < rows => Reference::Row(row),
            _ => Reference::Unknown,
        }
    }

    /// The value references of a table of `rows` rows, as "first..last".
    pub fn range(self, rows: usize) -> String {
        format!("{}..{}", self.vr(0), self.vr(rows.saturating_sub(1)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fmi3_references_are_positions_with_time_first() {
        assert_eq!(Numbering::Fmi3.resolve(1, 3), Reference::Time);
        assert_eq!(Numbering::Fmi3.resolve(2, 3), Reference::Row(0));
        assert_eq!(Numbering::Fmi3.resolve(4, 3), Reference::Row(2));
        assert_eq!(Numbering::Fmi3.resolve(5, 3), Reference::Unknown);
        assert_eq!(Numbering::Fmi3.resolve(0, 3), Reference::Unknown);
        assert_eq!(Numbering::Fmi2.resolve(0, 3), Reference::Row(0));
        assert_eq!(Numbering::Fmi2.resolve(3, 3), Reference::Unknown);
        assert_eq!(Numbering::Fmi2.resolve(u32::MAX, 3), Reference::Unknown);
    }
}
