model: full
