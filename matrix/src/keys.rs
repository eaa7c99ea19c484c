//! Dotted scenario keys (`physics_plant.tire.mu_adhesion`) set on a TOML table, and the scenario it makes.

use crate::error::KeyError;
use agv_sim::Scenario;
use serde::Deserialize;

/// Sets `key` (dot-separated table names, then the field) in `table`, making the tables on the way.
pub fn set(table: &mut toml::Table, key: &str, value: toml::Value) -> Result<(), KeyError> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(KeyError::NotDotted(key.to_string()));
    }
    let (field, path) = parts.split_last().expect("split gives at least one part");
    let mut current = table;
    for (depth, part) in path.iter().enumerate() {
        let entry = current.entry(part.to_string()).or_insert_with(|| toml::Value::Table(toml::Table::new()));
        current = entry.as_table_mut().ok_or_else(|| KeyError::ValueNotTable(parts[..=depth].join(".")))?;
    }
    current.insert(field.to_string(), value);
    Ok(())
}

/// The value at `key`, if the table has one.
pub fn get<'a>(table: &'a toml::Table, key: &str) -> Option<&'a toml::Value> {
    let mut parts = key.split('.');
    let mut value = table.get(parts.next()?)?;
    for part in parts {
        value = value.as_table()?.get(part)?;
    }
    Some(value)
}

/// True when `value` is or holds a NaN.
pub fn has_nan(value: &toml::Value) -> bool {
    match value {
        toml::Value::Float(f) => f.is_nan(),
        toml::Value::Array(a) => a.iter().any(has_nan),
        toml::Value::Table(t) => t.values().any(has_nan),
        _ => false,
    }
}

/// The scenario a table describes, in exactly the schema of `agv simulate --scenario` (unknown keys and wrong
/// types are errors; values are validated when the case runs).
pub fn scenario_of(table: &toml::Table) -> Result<Scenario, KeyError> {
    Scenario::deserialize(toml::Value::Table(table.clone())).map_err(KeyError::Scenario)
}

/// A value as text for tables and file names: numbers as they read back, strings bare.
pub fn display(value: &toml::Value) -> String {
    match value {
        toml::Value::String(s) => s.clone(),
        toml::Value::Float(f) => format!("{f:?}"),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::Boolean(b) => b.to_string(),
        other => other.to_string(),
    }
}

/// A value as a number, for plots and boundary follow keys.
pub fn number(value: &toml::Value) -> Option<f64> {
    value.as_float().or_else(|| value.as_integer().map(|i| i as f64))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dotted_keys_reach_nested_fields_and_refuse_values_as_tables() {
        let mut t = toml::Table::new();
        set(&mut t, "physics_plant.tire.mu_adhesion", toml::Value::Float(0.3)).unwrap();
        set(&mut t, "stop_time", toml::Value::Float(10.0)).unwrap();
        assert_eq!(scenario_of(&t).unwrap().physics_plant.tire.mu_adhesion, 0.3);
        assert_eq!(get(&t, "physics_plant.tire.mu_adhesion"), Some(&toml::Value::Float(0.3)));
        assert!(set(&mut t, "stop_time.x", toml::Value::Float(1.0))
            .unwrap_err()
            .to_string()
            .contains("`stop_time` is a value"));
        set(&mut t, "physics_plant.tire.mu_adhesio", toml::Value::Float(0.3)).unwrap();
        assert!(scenario_of(&t).unwrap_err().to_string().contains("mu_adhesio"));
    }
}
