# Movies of the flow (issue 12). Being written; the targets are listed here as they land.
MOVIE_OUTPUTS = []
