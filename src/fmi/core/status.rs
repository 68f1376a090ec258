pub enum Status {
    Ok,
}
