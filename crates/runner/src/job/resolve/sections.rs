//! The refusal of another kind's table: each kind declares the tables of the
//! job file that are its own ([`Study::sections`]); any other one present is
//! refused here, once for every kind, at its place in the file and naming the
//! kinds it belongs to.

use std::ops::Range;

use super::Checker;
use crate::job::error::JobError;
use crate::job::resolved::JobKind;
use crate::job::schema::JobFile;
use crate::kinds::{Section, Study};

/// Where `section` stands in `file`, if it is there.
fn place(file: &JobFile, section: Section) -> Option<Range<usize>> {
    match section {
        Section::Continuation => file.continuation.as_ref().map(|t| t.span()),
        Section::Map => file.map.as_ref().map(|t| t.span()),
        Section::Forced => file.forced.as_ref().map(|t| t.span()),
        Section::RegionMap => file.region_map.as_ref().map(|t| t.span()),
    }
}

/// The kinds that take `section`, as a job file names them:
/// `kind = "a"`, `kind = "a" and "b"`, `kind = "a", "b" and "c"`.
fn owners(section: Section) -> String {
    let names: Vec<String> = JobKind::ALL
        .iter()
        .filter(|k| k.study().sections().contains(&section))
        .map(|k| format!("\"{}\"", k.name()))
        .collect();
    match names.split_last() {
        Some((last, [])) => format!("kind = {last}"),
        Some((last, rest)) => format!("kind = {} and {last}", rest.join(", ")),
        None => "no kind".into(),
    }
}

impl Checker<'_> {
    /// The first table of `file` (in [`Section::ALL`] order) that `study` does
    /// not take, refused at its place.
    pub(super) fn foreign_sections(
        &self,
        file: &JobFile,
        kind: JobKind,
        study: &dyn Study,
    ) -> Result<(), JobError> {
        let own = study.sections();
        let foreign = Section::ALL
            .into_iter()
            .filter(|s| !own.contains(s))
            .find_map(|s| place(file, s).map(|at| (s, at)));
        match foreign {
            Some((section, at)) => Err(self.error(
                at,
                section.key(),
                format!(
                    "[{}] belongs to {}, not to kind = \"{}\"",
                    section.key(),
                    owners(section),
                    kind.name()
                ),
            )),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use std::path::Path;

    use crate::job::resolve::resolve;
    use crate::job::resolved::JobKind;
    use crate::kinds::Section;

    /// A minimal table of `section` for a job file.
    fn table(section: Section) -> &'static str {
        match section {
            Section::Continuation => "[continuation]\nstart = -1.0\n",
            Section::Map => "[map]\nx_count = 3\n",
            Section::Forced => "[forced]\nperiods = 10\n",
            Section::RegionMap => "[region_map]\nseed_lines = 3\n",
        }
    }

    /// Every kind refuses every table it does not declare, at the table's line
    /// and naming its key and the kinds it belongs to; the owners' list comes
    /// from the declarations, checked here against the kinds written out.
    #[test]
    fn every_kind_refuses_the_tables_of_the_others_at_their_place() {
        let owners = |s: Section| match s {
            Section::Continuation => "kind = \"branches\" and \"region_map\"",
            Section::Map => "kind = \"stability_map\"",
            Section::Forced => "kind = \"forced\", \"forced_map\" and \"forced_branch\"",
            Section::RegionMap => "kind = \"region_map\"",
        };
        let mut refused = 0;
        for &kind in JobKind::ALL {
            for section in Section::ALL {
                if kind.study().sections().contains(&section) {
                    continue;
                }
                // The kind's line, an empty `[model]` on lines 3-4, the table on line 5.
                let text = format!(
                    "name = \"t\"\nkind = \"{}\"\n[model]\n\n{}",
                    kind.name(),
                    table(section)
                );
                let e = resolve(Path::new("t.toml"), &text).unwrap_err().to_string();
                let owners = owners(section);
                assert!(
                    e.contains("t.toml:5:1")
                        && e.contains(&format!("key `{}`", section.key()))
                        && e.contains(owners)
                        && e.contains(&format!("not to kind = \"{}\"", kind.name())),
                    "{kind:?} with [{}]: {e}",
                    section.key()
                );
                refused += 1;
            }
        }
        // branches 3, stability_map 3, the three forced kinds 3 each,
        // region_map 2, toy 4.
        assert_eq!(refused, 3 + 3 + 3 * 3 + 2 + 4);
    }

    /// A kind's own tables pass the check (their values are the kind's to
    /// check).
    #[test]
    fn a_kinds_own_tables_pass() {
        for (kind, text) in [
            ("branches", "[continuation]\nstart = -1.0\n"),
            ("stability_map", "[map]\nx_count = 3\n"),
            ("forced", "[model]\nomega = 2.0\n[forced]\nperiods = 10\n"),
        ] {
            let text = format!("name = \"t\"\nkind = \"{kind}\"\n{text}");
            resolve(Path::new("t.toml"), &text).unwrap_or_else(|e| panic!("{kind}: {e}"));
        }
    }
}
