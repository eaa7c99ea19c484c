//! FMI export layer (work in progress).
