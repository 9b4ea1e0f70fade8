//! How a failed command's error is printed: its context chain, each reason once.

/// The error and its causes joined by ": ", skipping a cause whose text the line already holds. Library
/// errors that embed their source in their message (`"{file}: cannot read: {source}"`) and also return
/// it as `source()` would otherwise print that reason twice.
pub fn error_chain(err: &anyhow::Error) -> String {
    let mut line = String::new();
    for cause in err.chain() {
        let text = cause.to_string();
        if line.contains(&text) {
            continue;
        }
        if !line.is_empty() {
            line.push_str(": ");
        }
        line.push_str(&text);
    }
    line
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, thiserror::Error)]
    #[error("a.ron: cannot read: {source}")]
    struct Embeds {
        #[source]
        source: std::io::Error,
    }

    #[test]
    fn a_reason_embedded_in_its_message_is_printed_once() {
        let io = std::io::Error::new(std::io::ErrorKind::NotFound, "No such file");
        let err = anyhow::Error::new(Embeds { source: io }).context("loading the scenario");
        assert_eq!(
            error_chain(&err),
            "loading the scenario: a.ron: cannot read: No such file"
        );
    }
}
