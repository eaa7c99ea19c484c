//! The models exported as FMUs: a variable table and a [`crate::Model`] impl each.

pub mod controller;
pub mod plant;
