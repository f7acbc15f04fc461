"""The paper's tables (Tables 1-7, paper units) and the workbook's assumptions, as CSV files.

Installed as the package ``rotorlib.data`` (see pyproject.toml) so that a non-editable install
ships them; read them through :data:`rotorlib.viscoelastic.DATA_DIR`. What each file holds and why
every assumed value was chosen: ``data/README.md``.
"""
