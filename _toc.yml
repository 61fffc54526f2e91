# Table of contents: register every chapter here (paths relative to the repo root,
# without the file extension). See README.md, "Adding a chapter".
# Chapters are numbered (1, 2, ... continuing across the numbered parts,
# html.use_multitoc_numbering in _config.yml); the appendices and the reference part are not.
format: jb-book
root: book/intro
parts:
  - caption: The model
    numbered: true
    chapters:
      - file: book/model
      - file: book/rigid
      - file: book/exact
      - file: book/numerics
  - caption: Results
    numbered: true
    chapters:
      - file: book/results
      - file: book/injury_index
      - file: book/explore
      - file: book/limits
  - caption: Appendices
    chapters:
      - file: book/paper_vs_book
      - file: book/notation
      - file: book/verification
  - caption: Reference
    chapters:
      - file: book/exercises
      - file: book/references
