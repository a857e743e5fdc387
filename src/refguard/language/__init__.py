"""Language: instructions -> primitive queries; clarification replies -> constraints."""
