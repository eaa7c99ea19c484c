//! A model's messages in the names users see: the model names its parameters by their keys (`tire.mu_slide`),
//! the FMU by its variable names (`slidingFrictionCoefficient`); the table's keys translate one into the other.

use crate::row::Row;

/// The variable names a key stands for: the row with that key, or every row under it (`body` names all the
/// `body.*` rows, `eta` all the `eta[i]`); the key itself when no row has it.
pub fn names_of<P: 'static, I: 'static, O: 'static>(rows: &[Row<P, I, O>], key: &str) -> String {
    if let Some(row) = rows.iter().find(|r| r.key() == Some(key)) {
        return row.name.to_string();
    }
    let under: Vec<&str> = rows
        .iter()
        .filter(|r| {
            r.key()
                .is_some_and(|k| k.strip_prefix(key).is_some_and(|rest| rest.starts_with('.') || rest.starts_with('[')))
        })
        .map(|r| r.name)
        .collect();
    if under.is_empty() {
        key.to_string()
    } else {
        under.join(", ")
    }
}

/// `text` with every whole word that is a row's key replaced by that row's variable name.
pub fn in_fmi_names<P: 'static, I: 'static, O: 'static>(rows: &[Row<P, I, O>], text: &str) -> String {
    let is_key_char = |c: char| c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '[' | ']');
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(start) = rest.find(is_key_char) {
        out.push_str(&rest[..start]);
        let word_len = rest[start..].find(|c: char| !is_key_char(c)).unwrap_or(rest.len() - start);
        let word = &rest[start..start + word_len];
        // A sentence's full stop is not part of the key.
        let key = word.trim_end_matches('.');
        match rows.iter().find(|r| r.key() == Some(key)) {
            Some(row) => {
                out.push_str(row.name);
                out.push_str(&word[key.len()..]);
            }
            None => out.push_str(word),
        }
        rest = &rest[start + word_len..];
    }
    out.push_str(rest);
    out
}

/// The FMU's message for a parameter the model refused: `variable: reason`, both in FMI names.
pub fn refusal<P: 'static, I: 'static, O: 'static>(rows: &[Row<P, I, O>], key: &str, reason: &str) -> String {
    format!("{}: {}", names_of(rows, key), in_fmi_names(rows, reason))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variable::{Value, VarType};

    #[derive(Default)]
    struct Params {
        mu: f64,
        mu_slide: f64,
    }

    fn rows() -> Vec<Row<Params, (), ()>> {
        vec![
            Row::parameter("frictionCoefficient", VarType::Real, "", "", "tire.mu", &|p| Value::Real(p.mu), &|p, v| {
                p.mu = v.real();
                Ok(())
            }),
            Row::parameter(
                "slidingFrictionCoefficient",
                VarType::Real,
                "",
                "",
                "tire.mu_slide",
                &|p| Value::Real(p.mu_slide),
                &|p, v| {
                    p.mu_slide = v.real();
                    Ok(())
                },
            ),
        ]
    }

    #[test]
    fn keys_become_variable_names_as_whole_words_only() {
        let rows = rows();
        assert_eq!(names_of(&rows, "tire.mu_slide"), "slidingFrictionCoefficient");
        assert_eq!(names_of(&rows, "tire"), "frictionCoefficient, slidingFrictionCoefficient");
        assert_eq!(names_of(&rows, "ti"), "ti");
        assert_eq!(
            in_fmi_names(&rows, "tire.mu_slide 0.9 exceeds tire.mu. (tire.mu_x stays)"),
            "slidingFrictionCoefficient 0.9 exceeds frictionCoefficient. (tire.mu_x stays)"
        );
        assert_eq!(refusal(&rows, "tire.mu", "must be > 0"), "frictionCoefficient: must be > 0");
    }
}
