horizon: twenty
