# Reserved: being built (issue 7).
