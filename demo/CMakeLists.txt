# luster-demo: headless walkthrough renderer (and, later, the interactive viewer).
