//! `reads_as!`: a model's parameter, input or output type that wraps a library's type and reads as it, so that
//! the variable table's rows name the library's fields (`tire.mu_slide`) rather than a path through the wrapper.

/// Makes `$wrapper` dereference to its field `$field` of type `$inner`, shared and mutable:
///
/// ```ignore
/// agv_fmi::reads_as!(PlantSetup => physics: PhysicsParams);
/// ```
#[macro_export]
macro_rules! reads_as {
    ($wrapper:ty => $field:ident : $inner:ty) => {
        impl ::std::ops::Deref for $wrapper {
            type Target = $inner;
            fn deref(&self) -> &$inner {
                &self.$field
            }
        }

        impl ::std::ops::DerefMut for $wrapper {
            fn deref_mut(&mut self) -> &mut $inner {
                &mut self.$field
            }
        }
    };
}
