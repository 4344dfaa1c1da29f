float g() { return 0.0; }
/* this comment never ends
