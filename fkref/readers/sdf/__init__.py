"""The SDFormat reader: `reader` (the model), `xml` (elements, includes, versions),
`frames` (poses and frame semantics), `elements` (links and joints)."""
