# The paper's model with social repulsion, clogging statistics and the C8 verdict (issue 11, items 5-7).
# Being written; the targets are listed here as they land.
SOCIAL_OUTPUTS = []
