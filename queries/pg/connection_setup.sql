-- Run on every connection before anything else. Times are written in UTC.
SET client_min_messages = warning;
SET TIME ZONE 'UTC';
